// SPDX-License-Identifier: MIT
// The checked YAML reader: values are read correctly, and every kind of input error is reported
// with file:line:column, the full key path and what was expected.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/util/input_error.hpp"
#include "core/util/yaml_reader.hpp"

namespace demcheck {
namespace {

// The reader outlives its YamlDoc here on purpose: it keeps the nodes alive itself.
MapReader root_of(const std::string& text) {
  return YamlDoc::from_string(text, "scene.yaml").root();
}

// Runs f, which must throw InputError, and returns that error.
InputError input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError was thrown";
  return InputError("", 0, 0, "", "<no error>");
}

void expect_at(const InputError& e, int line, int column, const std::string& path) {
  EXPECT_EQ(e.file(), "scene.yaml") << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_EQ(e.key_path(), path) << e.what();
}

const char* const kScene =
    "dt: 1e-4\n"                     // 1
    "steps: 1000\n"                  // 2
    "big: 9007199254740993\n"        // 3
    "verbose: false\n"               // 4
    "name: \"drop test\"\n"          // 5
    "gravity: [0, 0, -9.81]\n"       // 6
    "contact:\n"                     // 7
    "  law: hertz\n"                 // 8
    "  normal: {stiffness: 1.5e6}\n" // 9
    "forces:\n"                      // 10
    "  - {kind: drag, c: 0.5}\n"     // 11
    "  - {kind: spring, c: 2}\n";    // 12

TEST(YamlReader, ReadsValuesOfEverySupportedType) {
  MapReader r = root_of(kScene);
  EXPECT_EQ(r.positive("dt"), 1e-4);
  EXPECT_EQ(r.required<int>("steps"), 1000);
  EXPECT_EQ(r.required<std::int64_t>("big"), INT64_C(9007199254740993));  // not via a double
  EXPECT_FALSE(r.required<bool>("verbose"));
  EXPECT_EQ(r.required<std::string>("name"), "drop test");
  EXPECT_EQ(r.list<double>("gravity", 3), (std::vector<double>{0, 0, -9.81}));
  MapReader contact = r.map("contact");
  EXPECT_EQ(contact.path(), "contact");
  EXPECT_EQ(contact.choice("law", {"linear", "hertz"}), "hertz");
  EXPECT_EQ(contact.map("normal").in_range("stiffness", 0.0, 1e9), 1.5e6);
  std::vector<MapReader> forces = r.list_of_maps("forces");
  ASSERT_EQ(forces.size(), 2u);
  EXPECT_EQ(forces[1].path(), "forces[1]");
  EXPECT_EQ(forces[0].required<std::string>("kind"), "drag");
  EXPECT_EQ(forces[1].nonnegative("c"), 2.0);
  forces[0].required<double>("c");
  forces[1].allow("kind");
  // Absent optional keys give the fallback; present ones their value.
  EXPECT_EQ(r.optional<double>("end_time", 2.5), 2.5);
  EXPECT_EQ(r.optional<int>("steps", 7), 1000);
  EXPECT_EQ(r.positive_or("damping", 0.25), 0.25);
  EXPECT_EQ(r.positive_or<int>("steps", 3), 1000);
  EXPECT_EQ(r.choice("integrator", {"verlet", "euler"}, "verlet"), "verlet");
  EXPECT_FALSE(r.optional_map("fluid").has_value());
  EXPECT_TRUE(r.has("contact"));
  EXPECT_FALSE(r.has("fluid"));
  EXPECT_NO_THROW(r.finish());  // every key was read or allowed, sub-maps included
}

TEST(YamlReader, ReadsIntegersWrittenWithExponentAndTheFullBooleanSpelling) {
  MapReader r = root_of("a: 1e6\nb: +42\nc: -7\nd: True\ne: FALSE\nf: [1, 2]\ng: plain text\n");
  EXPECT_EQ(r.required<int>("a"), 1000000);
  EXPECT_EQ(r.required<int>("b"), 42);
  EXPECT_EQ(r.required<std::int64_t>("c"), -7);
  EXPECT_TRUE(r.required<bool>("d"));
  EXPECT_FALSE(r.required<bool>("e"));
  auto f = r.array<int, 2>("f");
  EXPECT_EQ(f[0], 1);
  EXPECT_EQ(f[1], 2);
  EXPECT_EQ(r.required<std::string>("g"), "plain text");
  EXPECT_EQ(r.keys(), (std::vector<std::string>{"a", "b", "c", "d", "e", "f", "g"}));
}

TEST(YamlReader, ExactMessageForAnOutOfRangeNumber) {
  MapReader r = root_of("dt: 1e-4\ncontact:\n  normal:\n    stiffness: -3\n");
  InputError e = input_error([&] { r.map("contact").map("normal").positive("stiffness"); });
  EXPECT_STREQ(e.what(),
               "scene.yaml:4:16: contact.normal.stiffness: expected a positive number, got '-3'");
  expect_at(e, 4, 16, "contact.normal.stiffness");
  EXPECT_EQ(e.message(), "expected a positive number, got '-3'");
}

TEST(YamlReader, ExactMessageForAnUnknownKeyAtItsOwnPosition) {
  MapReader r = root_of("contact:\n  law: linear\n  restitution: 0.9\n  stifness: 5\n");
  MapReader c = r.map("contact");
  c.choice("law", {"linear", "hertz"});
  c.in_range("restitution", 0, 1);
  c.positive_or("stiffness", 1e5);
  InputError e = input_error([&] { r.finish(); });  // found through the root
  EXPECT_STREQ(e.what(),
               "scene.yaml:4:3: contact.stifness: unknown key 'stifness' "
               "(allowed here: law, restitution, stiffness)");
  InputError again = input_error([&] { c.finish(); });  // and from the sub-map itself
  EXPECT_STREQ(again.what(), e.what());
}

TEST(YamlReader, FinishReportsTheFirstUnreadKeyInDocumentOrderAndHonoursAllow) {
  MapReader r = root_of("a: 1\nsub:\n  x: 1\n  y: 2\nnote: hello\nz: 3\n");
  r.required<int>("a");
  r.map("sub").required<int>("x");
  r.allow("note");
  InputError e = input_error([&] { r.finish(); });
  expect_at(e, 4, 3, "sub.y");
  EXPECT_EQ(e.message(), "unknown key 'y' (allowed here: x)");
  r.map("sub").allow("y");  // map() returns the same bookkeeping each time
  e = input_error([&] { r.finish(); });
  expect_at(e, 6, 1, "z");
  EXPECT_EQ(e.message(), "unknown key 'z' (allowed here: a, sub, note)");
  r.required<int>("z");
  EXPECT_NO_THROW(r.finish());
}

TEST(YamlReader, SyntaxErrorCarriesLineAndColumn) {
  InputError e = input_error([] { YamlDoc::from_string("a: 1\n  b: 2\n", "scene.yaml"); });
  expect_at(e, 2, 4, "");
  EXPECT_STREQ(e.what(), "scene.yaml:2:4: illegal map value");
  e = input_error([] { YamlDoc::from_string("a: 1\nb: [1, 2\n", "other.yaml"); });
  EXPECT_EQ(e.file(), "other.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_GT(e.column(), 0);
}

TEST(YamlReader, EmptyOrMultipleDocumentsAndNonMapRootAreRejected) {
  for (const char* text : {"", "# only a comment\n", "~\n"}) {
    InputError e = input_error([&] { YamlDoc::from_string(text, "scene.yaml"); });
    EXPECT_STREQ(e.what(), "scene.yaml: empty document") << "text: " << text;
  }
  InputError e = input_error([] { YamlDoc::from_string("a: 1\n---\nb: 2\n", "scene.yaml"); });
  EXPECT_EQ(e.message(), "expected a single YAML document; a second document (or content yaml-cpp cannot parse) starts here");
  EXPECT_EQ(e.line(), 2);  // the --- that opens it
  // A lone "," made yaml-cpp 0.7's LoadAll loop forever (verification/fuzz finding): now an error.
  e = input_error([] { YamlDoc::from_string(",", "scene.yaml"); });
  EXPECT_EQ(e.file(), "scene.yaml");
  e = input_error([] { root_of("- 1\n- 2\n"); });
  EXPECT_EQ(e.message(), "expected a map at the top level, got a list");
}

TEST(YamlReader, FilesAreReadAndAMissingFileIsNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "demcheck_test_yaml_reader.yaml").string();
  {
    std::ofstream out(path);
    out << "dt: 0.5\nsteps: x\n";
  }
  YamlDoc doc = YamlDoc::from_file(path);
  EXPECT_EQ(doc.name(), path);
  EXPECT_EQ(doc.root().required<double>("dt"), 0.5);
  InputError e = input_error([&] { doc.root().required<int>("steps"); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 2);
  std::filesystem::remove(path);
  const std::string missing = (dir / "demcheck_no_such_file.yaml").string();
  e = input_error([&] { YamlDoc::from_file(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find(missing + ": cannot open file"), std::string::npos)
      << e.what();
}

TEST(YamlReader, MissingRequiredKeyNamesTheFullPathAtTheEnclosingMap) {
  MapReader r = root_of("dt: 1\ncontact:\n  law: linear\n");
  InputError e = input_error([&] { r.map("contact").required<double>("stiffness"); });
  expect_at(e, 3, 3, "contact.stiffness");
  EXPECT_EQ(e.message(), "missing required key");
  e = input_error([&] { r.map("fluid"); });
  expect_at(e, 1, 1, "fluid");
}

TEST(YamlReader, WrongTypesAreReportedWithWhatWasFound) {
  MapReader r = root_of(
      "n: abc\ni: 1.5\nb: yes\ns: [a]\nq: \"3\"\nm: 4\nl: 5\nnul:\nbig: 3000000000\n"
      "inf: .inf\nnan: nan\nhuge: 1e400\nminf: -Infinity\n");
  struct Case {
    std::function<void()> read;
    int line, column;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[&] { r.required<double>("n"); }, 1, 4, "expected a number, got 'abc'"},
      {[&] { r.required<int>("i"); }, 2, 4, "expected an integer, got '1.5'"},
      {[&] { r.required<bool>("b"); }, 3, 4, "expected true or false, got 'yes'"},
      {[&] { r.required<std::string>("s"); }, 4, 4, "expected a string, got a list"},
      {[&] { r.required<double>("q"); }, 5, 4, "expected a number, got the string \"3\""},
      {[&] { r.map("m"); }, 6, 4, "expected a map, got '4'"},
      {[&] { r.list<double>("l"); }, 7, 4, "expected a list of numbers, got '5'"},
      {[&] { r.required<double>("nul"); }, 8, 1, "expected a number, got nothing"},
      {[&] { r.required<int>("big"); }, 9, 6,
       "expected an integer in [-2147483648, 2147483647], got '3000000000'"},
      {[&] { r.required<double>("inf"); }, 10, 6, "expected a finite number, got '.inf'"},
      {[&] { r.required<double>("nan"); }, 11, 6, "expected a finite number, got 'nan'"},
      {[&] { r.required<double>("huge"); }, 12, 7,
       "expected a number within double range, got '1e400'"},
      {[&] { r.required<double>("minf"); }, 13, 7, "expected a finite number, got '-Infinity'"},
  };
  for (const Case& c : cases) {
    InputError e = input_error(c.read);
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.message(), c.message) << e.what();
  }
  EXPECT_EQ(r.required<std::int64_t>("big"), INT64_C(3000000000));  // fits 64 bits
}

TEST(YamlReader, ListLengthAndElementErrorsNameTheElement) {
  MapReader r = root_of("g: [0, -9.81]\nv: [1, x, 3]\none: [1, 2]\n");
  InputError e = input_error([&] { r.list<double>("g", 3); });
  expect_at(e, 1, 4, "g");
  EXPECT_EQ(e.message(), "expected a list of 3 numbers, got 2");
  e = input_error([&] { r.array<double, 1>("one"); });
  EXPECT_EQ(e.message(), "expected a list of 1 number, got 2");
  e = input_error([&] { r.list<int>("v"); });
  expect_at(e, 2, 8, "v[1]");
  EXPECT_EQ(e.message(), "expected an integer, got 'x'");
}

TEST(YamlReader, NumericRangeChecks) {
  MapReader r = root_of("e: 1.5\nz: 0\nn: -1\nk: 0\n");
  EXPECT_EQ(input_error([&] { r.in_range("e", 0, 1); }).message(),
            "expected a number in [0, 1], got '1.5'");
  EXPECT_EQ(r.nonnegative("z"), 0.0);
  EXPECT_EQ(input_error([&] { r.positive("z"); }).message(),
            "expected a positive number, got '0'");
  EXPECT_EQ(input_error([&] { r.nonnegative_or("n", 1.0); }).message(),
            "expected a non-negative number, got '-1'");
  EXPECT_EQ(input_error([&] { r.positive<int>("k"); }).message(),
            "expected a positive integer, got '0'");
  EXPECT_EQ(input_error([&] { r.in_range_or<int>("n", 0, 10, 5); }).message(),
            "expected an integer in [0, 10], got '-1'");
  EXPECT_EQ(r.in_range_or("absent", 0.0, 1.0, 0.5), 0.5);
}

TEST(YamlReader, DuplicateKeyIsReportedAtItsSecondOccurrence) {
  InputError e = input_error([] { root_of("dt: 1\nsteps: 2\ndt: 3\n"); });
  expect_at(e, 3, 1, "dt");
  EXPECT_EQ(e.message(), "duplicate key 'dt' (first at line 1)");
  MapReader r = root_of("contact: {k: 1, k: 2}\n");  // nested: found when the map is opened
  e = input_error([&] { r.map("contact"); });
  expect_at(e, 1, 17, "contact.k");
}

TEST(YamlReader, BadChoiceListsTheAllowedValues) {
  MapReader r = root_of("law: hetz\nmode: [a]\n");
  InputError e = input_error([&] { r.choice("law", {"linear", "hertz"}); });
  expect_at(e, 1, 6, "law");
  EXPECT_EQ(e.message(), "expected one of 'linear', 'hertz'; got 'hetz'");
  e = input_error([&] { r.choice("mode", {"a", "b"}, "a"); });
  EXPECT_EQ(e.message(), "expected one of 'a', 'b'; got a list");
  EXPECT_THROW(r.choice("other", {"a", "b"}, "c"), std::logic_error);  // caller's mistake
}

TEST(YamlReader, NestedPathsThroughListsOfMaps) {
  MapReader r = root_of(
      "a:\n"
      "  b:\n"
      "    - {c: 1}\n"
      "    - {c: oops}\n"
      "    - 7\n");
  InputError e = input_error([&] { r.map("a").list_of_maps("b"); });
  expect_at(e, 5, 7, "a.b[2]");
  EXPECT_EQ(e.message(), "expected a map, got '7'");
  MapReader ok = root_of("a:\n  b:\n    - {c: 1}\n    - {c: oops}\n");
  e = input_error([&] { ok.map("a").list_of_maps("b")[1].required<double>("c"); });
  EXPECT_STREQ(e.what(), "scene.yaml:4:11: a.b[1].c: expected a number, got 'oops'");
}

TEST(YamlReader, CallerErrorsAndMarksPointAtTheKey) {
  MapReader r = root_of("fluid: {}\nforces:\n  lubrication: true\n");
  MapReader f = r.map("forces");
  Mark m = f.mark("lubrication");
  EXPECT_EQ(m.line, 3);
  EXPECT_EQ(m.column, 16);
  InputError e = f.error("lubrication", "lubrication needs a fluid viscosity");
  EXPECT_STREQ(e.what(),
               "scene.yaml:3:16: forces.lubrication: lubrication needs a fluid viscosity");
  e = f.error_here("needs at least one force");
  expect_at(e, 3, 3, "forces");
  EXPECT_EQ(InputError::exit_code, 2);
}

TEST(InputErrorFormat, LeavesOutUnknownParts) {
  EXPECT_STREQ(InputError("run.dump", 0, 0, "", "truncated record").what(),
               "run.dump: truncated record");
  EXPECT_STREQ(InputError("run.dump", 7, 0, "atoms", "bad count").what(),
               "run.dump:7: atoms: bad count");
  EXPECT_STREQ(InputError("", 0, 0, "x.y", "bad").what(), "x.y: bad");
}

}  // namespace
}  // namespace demcheck
