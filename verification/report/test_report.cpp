// SPDX-License-Identifier: MIT
// `demcheck report` end to end through the binary: a real (small) sweep, the analytic suite and
// the error-against-run-time JSON (the stability map the report computes itself) -> report.html +
// report.md, then the checker
// (reports/check_report.py): every plot a non-blank PNG, every numeric table cell a number, every
// regime named. And the checker itself must fail on a blanked plot and on a non-number.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>


namespace fs = std::filesystem;

namespace {
const std::string kPython = "/usr/bin/python3";

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
bool has_matplotlib() { return fs::exists(kPython) && sh(kPython + " -c 'import matplotlib' 2>/dev/null") == 0; }

// Builds the report once for every test of this file.
struct Built {
  fs::path root, report;
  std::string log;
  int rc = -1;
};
const Built& built() {
  static Built b = [] {
    Built x;
    // One folder per process: ctest runs each test of this file as its own process, in parallel.
    x.root = fs::path(::testing::TempDir()) / ("report_e2e_" + std::to_string(::getpid()));
    fs::remove_all(x.root);
    // 200 grains in a pressure-wall shear cell, 30 time units, four shear rates down to the
    // quasi-static side: about 3 s on 2 cores, and enough cells for every yield metric to exist
    // with the coarser binning given in the analysis block.
    fs::create_directories(x.root);
    const std::string scene = (x.root / "scene.yaml").string();
    std::ofstream(scene) << "scene: small\ndimension: 2\ndomain: {size: [16, 24], periodic: [x]}\n"
                            "particles: {shape: disk, count: 200, diameter: {mean: 1.0, spread: 0.2}, seed: 5}\n"
                            "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.1}\n"
                            "  tangential: {law: history, friction: 0.4}\n"
                            "walls:\n  - {type: glued, side: bottom, thickness: 2.0}\n"
                            "  - {type: glued, side: top, thickness: 2.0, pressure: 1.0}\n"
                            "drive: {mean_shear_rate: 0.2}\ntime: {dt_over_tc: 0.02, duration: 30}\noutput: {every: 0.5}\n";
    std::ofstream(x.root / "tiny_sweep.yaml")
        << "sweep: tiny_shear\nlabel: small 2D shear cell\nscene: " << scene
        << "\nvary:\n  drive.mean_shear_rate: [0.005, 0.02, 0.1, 0.4]\n"
           "analysis: {from: 12, axes: z, width: 1.0, blocks: 4, resamples: 50, yield_bins: 8, yield_min_count: 4}\n"
           "jobs: 2\n";
    const std::string bin = DEMCHECK_BINARY, r = x.root.string(), log = r + "/log.txt";
    const std::string cmd =
        bin + " sweep " + r + "/tiny_sweep.yaml -o " + r + "/sweep > " + log + " 2>&1 && " + bin +
        " verify --filter 'linear' --json " + r + "/verify.json >> " + log + " 2>&1 && " + bin +
        " verify --work-precision --json " + r + "/wp.json >> " + log + " 2>&1 && " + bin + " report --name e2e -o " + r +
        "/out --sweep " + r + "/sweep --dt-sweep " + r + "/sweep --verify " + r + "/verify.json --work-precision " + r +
        "/wp.json >> " + log + " 2>&1";  // no --stability-map: the report computes the map itself
    x.rc = sh(cmd);
    x.log = slurp(log);
    x.report = x.root / "out" / "e2e";
    return x;
  }();
  return b;
}
}  // namespace

TEST(Report, EveryPlotExistsAndEveryTableCellHoldsANumber) {
  if (!has_matplotlib()) GTEST_SKIP() << "needs Debian's python3-matplotlib in " << kPython;
  const Built& b = built();
  ASSERT_EQ(b.rc, 0) << b.log;
  EXPECT_NE(b.log.find("report: "), std::string::npos) << b.log;
  EXPECT_NE(b.log.find("c_mu = "), std::string::npos) << "the headline prints c_mu\n" << b.log;
  ASSERT_TRUE(fs::exists(b.report / "report.html"));
  ASSERT_TRUE(fs::exists(b.report / "report_data.json"));
  const std::string out = b.root.string() + "/check.txt";
  const int rc = sh(kPython + " " + DEMCHECK_SOURCE_DIR + "/reports/check_report.py " + b.report.string() + " > " + out + " 2>&1");
  EXPECT_EQ(rc, 0) << slurp(out);
  // The sections the issue asks for are all there.
  const std::string html = slurp(b.report / "report.html");
  for (const char* s : {"sqrt(Pe)", "Fig. 3", "Error against run time", "Stability map", "Provenance", "tiny_shear"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(b.report / "plots")) pngs += e.path().extension() == ".png";
  EXPECT_GE(pngs, 6u) << "Fig. 2a, 2b/S4, 3, mu(I), work-precision, stability map";
  // The data carries what the report says it reports: provenance and error against run time.
  const nlohmann::json d = nlohmann::json::parse(slurp(b.report / "report_data.json"));
  for (const char* k : {"git_revision", "compiler", "cxx_flags", "lammps_version", "machine", "seeds", "threads"})
    EXPECT_TRUE(d["provenance"].contains(k)) << k;
  EXPECT_EQ(d["regimes"][0]["members"].size(), 4u);
  EXPECT_FALSE(d["work_precision"]["series"].empty());
  EXPECT_EQ(d["stability_map"]["cells"].size(), 72u) << "computed by the report when no file is given";
  EXPECT_EQ(d["stability_map"]["computed_by"], "demcheck report");
}

TEST(Report, TheCheckerFailsOnABlankPlotAndOnANonNumber) {
  if (!has_matplotlib()) GTEST_SKIP() << "needs Debian's python3-matplotlib in " << kPython;
  const Built& b = built();
  ASSERT_EQ(b.rc, 0) << b.log;
  const std::string html = slurp(b.report / "report.html");
  const fs::path bad = b.root / "bad";
  const std::string checker = kPython + " " + DEMCHECK_SOURCE_DIR + "/reports/check_report.py ";
  auto check_copy = [&](const std::string& content) {
    fs::remove_all(bad);
    fs::create_directories(bad);
    fs::copy_file(b.report / "report.md", bad / "report.md");
    fs::copy_file(b.report / "report_data.json", bad / "report_data.json");
    std::ofstream(bad / "report.html") << content;
    return sh(checker + bad.string() + " > /dev/null 2>&1");
  };
  EXPECT_EQ(check_copy(html), 0) << "an unchanged copy passes";
  // A numeric cell that holds text.
  std::string t = html;
  const auto k = t.find("<td class=\"num\"");
  ASSERT_NE(k, std::string::npos);
  const auto gt = t.find('>', k), lt = t.find('<', gt);
  t.replace(gt + 1, lt - gt - 1, "abc");
  EXPECT_EQ(check_copy(t), 1) << "'abc' in a numeric cell";
  // A plot replaced by a blank 200 x 200 white PNG.
  const std::string blank = b.root.string() + "/blank.b64";
  ASSERT_EQ(sh(kPython + " -c \"import base64,struct,zlib;w=h=200;raw=b''.join(b'\\x00'+b'\\xff'*3*w for _ in range(h));"
                         "c=lambda t,d:struct.pack('>I',len(d))+t+d+struct.pack('>I',zlib.crc32(t+d));"
                         "print(base64.b64encode(b'\\x89PNG\\r\\n\\x1a\\n'+c(b'IHDR',struct.pack('>IIBBBBB',w,h,8,2,0,0,0))"
                         "+c(b'IDAT',zlib.compress(raw))+c(b'IEND',b'')).decode())\" > " + blank),
            0);
  std::string b64 = slurp(blank);
  while (!b64.empty() && (b64.back() == '\n' || b64.back() == '\r')) b64.pop_back();
  t = html;
  const std::string tag = "data:image/png;base64,";
  const auto p = t.find(tag);
  ASSERT_NE(p, std::string::npos);
  const auto end = t.find('"', p);
  t.replace(p + tag.size(), end - p - tag.size(), b64);
  EXPECT_EQ(check_copy(t), 1) << "a blank plot";
}
