// SPDX-License-Identifier: MIT
#include "core/util/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <stdexcept>
#include <system_error>

namespace demcheck {
namespace detail {

struct Entry {
  std::string key;
  Mark key_mark;
  YAML::Node value;
  bool used = false;
  std::shared_ptr<MapState> child;                  // from map() / optional_map()
  std::vector<std::shared_ptr<MapState>> elements;  // from list_of_maps()
  bool elements_built = false;
};

struct MapState {
  std::string file;
  std::string path;
  Mark mark;
  std::vector<Entry> entries;        // document order; never resized after construction
  std::vector<std::string> known;    // every key the caller asked about, first mention first
  std::vector<std::string> allowed;  // keys declared through allow()
};

namespace {

Mark to_mark(const YAML::Mark& m) {
  if (m.is_null() || m.line < 0 || m.column < 0) return {};
  return {m.line + 1, m.column + 1};
}
bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
[[noreturn]] void fail(const Site& at, const std::string& message) {
  throw InputError(at.file, at.mark.line, at.mark.column, at.path, message);
}

// Quoted and block scalars, and explicit !!str, are strings: never numbers or booleans.
bool is_string_scalar(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}
bool is_plain_scalar(const YAML::Node& n) { return n.IsScalar() && !is_string_scalar(n); }

// How a value is shown after "got": 'text', the string "text", a map, a list, nothing.
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  std::string text = n.Scalar().size() > 40 ? n.Scalar().substr(0, 40) + "..." : n.Scalar();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return is_string_scalar(n) ? "the string \"" + text + "\"" : "'" + text + "'";
}

enum class Parse { ok, bad, nonfinite, out_of_range, nonintegral, inexact };

// A decimal number, whole: optional sign, digits, point, exponent; no hex, no spaces.
Parse parse_double(const std::string& s, double& out) {
  if (s.empty()) return Parse::bad;
  const std::size_t start = (s.size() > 1 && s[0] == '+' && s[1] != '-') ? 1 : 0;
  // YAML's spellings of infinity and NaN; from_chars itself takes "inf", "infinity", "nan".
  static const std::vector<std::string> special = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"};
  if (contains(special, s.substr(s[0] == '-' || start ? 1 : 0))) return Parse::nonfinite;
  const char* first = s.data() + start;
  const char* last = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  if (ptr != last || first == last) return Parse::bad;
  if (ec == std::errc::result_out_of_range) return Parse::out_of_range;
  if (ec != std::errc()) return Parse::bad;
  return std::isfinite(out) ? Parse::ok : Parse::nonfinite;
}

// A decimal integer, or a number with a point or exponent that is exactly integral and at most
// 2^53 in magnitude (so that "1e6" is a valid step count).
Parse parse_integer(const std::string& s, std::int64_t& out) {
  const std::size_t start = (s.size() > 1 && s[0] == '+' && s[1] != '-') ? 1 : 0;
  const char* first = s.data() + start;
  const char* last = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(first, last, out, 10);
  if (ptr == last && first != last) return ec == std::errc() ? Parse::ok : Parse::out_of_range;
  double d = 0;
  if (parse_double(s, d) != Parse::ok) return Parse::bad;
  if (std::trunc(d) != d) return Parse::nonintegral;
  if (std::fabs(d) > 9007199254740992.0) return Parse::inexact;
  out = static_cast<std::int64_t>(d);
  return Parse::ok;
}

template <class Int>
void decode_int(const YAML::Node& value, const Site& at, Int& out) {
  std::int64_t v = 0;
  Parse p = is_plain_scalar(value) ? parse_integer(value.Scalar(), v) : Parse::bad;
  constexpr auto lo = std::numeric_limits<Int>::min();
  constexpr auto hi = std::numeric_limits<Int>::max();
  if (p == Parse::ok && (v < lo || v > hi)) p = Parse::out_of_range;
  if (p == Parse::out_of_range)
    fail(at, fmt::format("expected an integer in [{}, {}], got {}", lo, hi, describe(value)));
  if (p == Parse::inexact)
    fail(at, "expected an integer (beyond 2^53 write out all digits), got " + describe(value));
  if (p != Parse::ok) fail(at, "expected an integer, got " + describe(value));
  out = static_cast<Int>(v);
}

// Reads a map's keys (document order), rejecting non-scalar and duplicate keys.
std::shared_ptr<MapState> make_state(const YAML::Node& node, const std::string& file,
                                     const std::string& path, Mark fallback) {
  auto s = std::make_shared<MapState>();
  s->file = file;
  s->path = path;
  s->mark = to_mark(node.Mark());
  if (s->mark.line == 0) s->mark = fallback;
  for (auto it = node.begin(); it != node.end(); ++it) {
    Mark km = to_mark(it->first.Mark());
    if (km.line == 0) km = s->mark;
    if (!it->first.IsScalar()) fail({file, km, path}, "expected a key, got " + describe(it->first));
    const std::string& name = it->first.Scalar();
    for (const Entry& e : s->entries)
      if (e.key == name)
        fail({file, km, join(path, name)},
             fmt::format("duplicate key '{}' (first at line {})", name, e.key_mark.line));
    Entry& added = s->entries.emplace_back();
    added.key = name;
    added.key_mark = km;
    added.value = it->second;
  }
  return s;
}

Entry* find(MapState& s, const std::string& key) {
  for (Entry& e : s.entries)
    if (e.key == key) return &e;
  return nullptr;
}
void note(MapState& s, const std::string& key) {
  if (!contains(s.known, key)) s.known.push_back(key);
}
// Where a key's value is: its own mark, or the key's mark for an empty value.
Mark value_mark(const Entry& e) {
  Mark m = e.value.IsNull() ? Mark{} : to_mark(e.value.Mark());
  return m.line == 0 ? e.key_mark : m;
}

using Unread = std::pair<const MapState*, const Entry*>;
void collect_unread(const MapState& s, std::vector<Unread>& out) {
  for (const Entry& e : s.entries) {
    if (!e.used && !contains(s.allowed, e.key)) out.emplace_back(&s, &e);
    if (e.child) collect_unread(*e.child, out);
    for (const auto& el : e.elements) collect_unread(*el, out);
  }
}

}  // namespace

void decode(const YAML::Node& value, const Site& at, double& out) {
  const Parse p = is_plain_scalar(value) ? parse_double(value.Scalar(), out) : Parse::bad;
  if (p == Parse::nonfinite) fail(at, "expected a finite number, got " + describe(value));
  if (p == Parse::out_of_range)
    fail(at, "expected a number within double range, got " + describe(value));
  if (p != Parse::ok) fail(at, "expected a number, got " + describe(value));
}
void decode(const YAML::Node& v, const Site& at, int& out) { decode_int(v, at, out); }
void decode(const YAML::Node& v, const Site& at, std::int64_t& out) { decode_int(v, at, out); }
void decode(const YAML::Node& value, const Site& at, bool& out) {
  if (is_plain_scalar(value)) {
    const std::string& s = value.Scalar();
    out = s == "true" || s == "True" || s == "TRUE";
    if (out || s == "false" || s == "False" || s == "FALSE") return;
  }
  fail(at, "expected true or false, got " + describe(value));
}
void decode(const YAML::Node& value, const Site& at, std::string& out) {
  if (!value.IsScalar()) fail(at, "expected a string, got " + describe(value));
  out = value.Scalar();
}

std::string show(double v) { return fmt::format("{}", v); }
std::string show(int v) { return std::to_string(v); }
std::string show(std::int64_t v) { return std::to_string(v); }

}  // namespace detail

using detail::Entry;
using detail::Site;

bool MapReader::has(const std::string& key) const {
  detail::note(*s_, key);
  return detail::find(*s_, key) != nullptr;
}
bool MapReader::has_map(const std::string& key) const {
  detail::note(*s_, key);
  const Entry* e = detail::find(*s_, key);
  return e != nullptr && e->value.IsMap();
}
const YAML::Node& MapReader::need(const std::string& key) const {
  detail::note(*s_, key);
  Entry* e = detail::find(*s_, key);
  if (!e) detail::fail({s_->file, s_->mark, detail::join(s_->path, key)}, "missing required key");
  e->used = true;
  return e->value;
}
Site MapReader::site(const std::string& key) const {
  return {s_->file, mark(key), detail::join(s_->path, key)};
}
Site MapReader::element_site(const std::string& key, std::size_t i, const YAML::Node& e) const {
  Mark m = e.IsNull() ? Mark{} : detail::to_mark(e.Mark());
  if (m.line == 0) m = mark(key);
  return {s_->file, m, detail::join(s_->path, key) + "[" + std::to_string(i) + "]"};
}

const YAML::Node& MapReader::need_list(const std::string& key, const detail::TypeName& element,
                                       const std::size_t* n) const {
  const YAML::Node& v = need(key);
  const std::string what =
      n ? fmt::format("a list of {} {}", *n, *n == 1 ? element.noun : element.plural)
        : std::string("a list of ") + element.plural;
  if (!v.IsSequence()) reject(key, what);
  if (n && v.size() != *n) throw error(key, fmt::format("expected {}, got {}", what, v.size()));
  return v;
}

void MapReader::reject(const std::string& key, const std::string& expected) const {
  const Entry* e = detail::find(*s_, key);
  throw error(key, "expected " + expected + ", got " +
                       (e ? detail::describe(e->value) : std::string("nothing")));
}

std::string MapReader::choice(const std::string& key,
                              const std::vector<std::string>& allowed) const {
  const YAML::Node& v = need(key);
  if (v.IsScalar() && detail::contains(allowed, v.Scalar())) return v.Scalar();
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
  throw error(key, "expected one of " + list + "; got " + detail::describe(v));
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                              const std::string& fallback) const {
  if (!detail::contains(allowed, fallback))
    throw std::logic_error("MapReader::choice: fallback '" + fallback + "' for key '" + key +
                           "' is not an allowed value");
  return has(key) ? choice(key, allowed) : fallback;
}

MapReader MapReader::map(const std::string& key) const {
  const YAML::Node& v = need(key);
  if (!v.IsMap()) reject(key, "a map");
  Entry* e = detail::find(*s_, key);
  if (!e->child) e->child = detail::make_state(v, s_->file, detail::join(s_->path, key), mark(key));
  return MapReader(e->child);
}
std::optional<MapReader> MapReader::optional_map(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return map(key);
}
std::vector<MapReader> MapReader::list_of_maps(const std::string& key) const {
  const YAML::Node& v = need(key);
  if (!v.IsSequence()) reject(key, "a list of maps");
  Entry* e = detail::find(*s_, key);
  if (!e->elements_built) {
    std::size_t i = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++i) {
      const Site at = element_site(key, i, *it);
      if (!it->IsMap()) detail::fail(at, "expected a map, got " + detail::describe(*it));
      e->elements.push_back(detail::make_state(*it, s_->file, at.path, at.mark));
    }
    e->elements_built = true;
  }
  std::vector<MapReader> out;
  for (const auto& el : e->elements) out.push_back(MapReader(el));
  return out;
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const Entry& e : s_->entries) out.push_back(e.key);
  return out;
}

InputError MapReader::error(const std::string& key, const std::string& message) const {
  const Mark m = mark(key);
  return InputError(s_->file, m.line, m.column, detail::join(s_->path, key), message);
}
InputError MapReader::error_here(const std::string& message) const {
  return InputError(s_->file, s_->mark.line, s_->mark.column, s_->path, message);
}

Mark MapReader::mark(const std::string& key) const {
  const Entry* e = detail::find(*s_, key);
  return e ? detail::value_mark(*e) : s_->mark;
}
Mark MapReader::mark() const { return s_->mark; }
const std::string& MapReader::path() const { return s_->path; }
const std::string& MapReader::file() const { return s_->file; }

void MapReader::allow(const std::string& key) const {
  detail::note(*s_, key);
  if (!detail::contains(s_->allowed, key)) s_->allowed.push_back(key);
}

void MapReader::finish() const {
  std::vector<detail::Unread> unread;
  detail::collect_unread(*s_, unread);
  if (unread.empty()) return;
  const auto [s, e] = *std::min_element(unread.begin(), unread.end(), [](auto& a, auto& b) {
    return std::pair(a.second->key_mark.line, a.second->key_mark.column) <
           std::pair(b.second->key_mark.line, b.second->key_mark.column);
  });
  std::string known;
  for (const std::string& k : s->known) known += (known.empty() ? "" : ", ") + k;
  detail::fail({s->file, e->key_mark, detail::join(s->path, e->key)},
               "unknown key '" + e->key + "' (" +
                   (known.empty() ? "no keys are allowed here" : "allowed here: " + known) + ")");
}

YamlDoc::YamlDoc(std::string name, YAML::Node node) : name_(std::move(name)), node_(node) {
  if (node_.IsMap()) root_ = detail::make_state(node_, name_, "", Mark{1, 1});
}

namespace {
// Records where documents start and nothing else: counts the documents without building them.
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& m) override { marks.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
}  // namespace

YamlDoc YamlDoc::from_string(const std::string& text, const std::string& name) {
  // Count at most two documents, then parse the first. YAML::LoadAll is not used: yaml-cpp 0.7
  // loops forever on some malformed input (a lone ","), returning empty documents without
  // consuming the bad token (jbeder/yaml-cpp#1040; found by verification/fuzz).
  YAML::Node doc;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() > 1) {
      const Mark m = detail::to_mark(starts.marks[1]);
      throw InputError(name, m.line, m.column, "", "expected a single YAML document; a second document (or content yaml-cpp cannot parse) starts here");
    }
    if (!starts.marks.empty()) doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const Mark m = detail::to_mark(e.mark);
    throw InputError(name, m.line, m.column, "", e.msg);
  }
  if (!doc || doc.IsNull()) throw InputError(name, 0, 0, "", "empty document");
  return YamlDoc(name, doc);
}

YamlDoc YamlDoc::from_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, 0, "", "cannot read file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  const int err = errno;
  if (!in)
    throw InputError(path, 0, 0, "",
                     "cannot open file" + (err ? ": " + std::string(std::strerror(err)) : ""));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, 0, "", "cannot read file");
  return from_string(text.str(), path);
}

MapReader YamlDoc::root() const {
  if (!root_) {
    const Mark m = detail::to_mark(node_.Mark());
    throw InputError(name_, m.line, m.column, "",
                     "expected a map at the top level, got " + detail::describe(node_));
  }
  return MapReader(root_);
}

}  // namespace demcheck
