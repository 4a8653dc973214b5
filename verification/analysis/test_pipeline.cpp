// SPDX-License-Identifier: MIT
// The analysis gives the same answer whichever producer wrote the trajectory: a reference-core run
// read from its H5MD file and from its LAMMPS export (dump custom + dump local) yields the same
// fields. And `demcheck analyze` writes its two files with the documented keys, refusing bad input
// with exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/analysis/analyze.hpp"
#include "core/integrate/run.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/io/lammps_local.hpp"
#include "core/lammps/translate.hpp"
#include "core/scene/embedded.hpp"

using namespace demcheck;

namespace {

// Runs an embedded scene for `duration` with a frame every `every`, contacts on, into `path`.
void run_short(const std::string& name, double duration, double every, const std::string& path) {
  Scene sc = load_scene_text(embedded_scene_text(name), "embedded:" + name);
  sc.duration = duration;
  sc.steps = 0;
  sc.output_every = every;
  sc.output_contacts = true;
  sc.xdmf = false;
  RunOptions o;
  o.progress = false;
  o.output_file = path;
  run_scene(sc, o);
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::isfinite(a[k]) || std::isfinite(b[k])) m = std::max(m, std::fabs(a[k] - b[k]));
  return m;
}

void expect_same_fields(const Fields& a, const Fields& b, const char* what) {
  ASSERT_EQ(a.rho.size(), b.rho.size());
  // 1e-12 of each field's scale: the export prints 17 significant digits, so the inputs agree to
  // the last bit and only summation order could differ.
  double rho_scale = 0, p_scale = 0, v_scale = 0, t_scale = 0;
  for (std::size_t k = 0; k < a.rho.size(); ++k) {
    rho_scale = std::max(rho_scale, a.rho[k]);
    p_scale = std::max(p_scale, a.contact_stress[k].cwiseAbs().maxCoeff());
    if (std::isfinite(a.temperature[k])) t_scale = std::max(t_scale, a.temperature[k]);
    if (a.rho[k] > 0) v_scale = std::max(v_scale, a.velocity[k].norm());
  }
  ASSERT_GT(p_scale, 0) << what << ": no contact stress, the comparison would be empty";
  ASSERT_GT(t_scale, 0) << what;
  std::vector<double> ta = a.temperature, tb = b.temperature, ga = a.gdot, gb = b.gdot;
  EXPECT_LE(max_abs_diff(a.rho, b.rho), 1e-12 * rho_scale) << what;
  EXPECT_LE(max_abs_diff(ta, tb), 1e-12 * t_scale) << what;
  EXPECT_LE(max_abs_diff(ga, gb), 1e-12 * (1 + v_scale)) << what;
  for (std::size_t k = 0; k < a.rho.size(); ++k) {
    EXPECT_LE((a.contact_stress[k] - b.contact_stress[k]).cwiseAbs().maxCoeff(), 1e-12 * p_scale) << what << " " << k;
    if (a.rho[k] > 0) {
      EXPECT_LE((a.velocity[k] - b.velocity[k]).norm(), 1e-12 * v_scale) << what << " " << k;
    }
  }
}

}  // namespace

TEST(Pipeline, H5mdAndItsLammpsExportGiveTheSameFields) {
  const std::string dir = ::testing::TempDir();
  struct Case {
    const char* scene;
    double shear_rate;  // the Lees-Edwards rate the dump cannot carry
    std::array<bool, 3> axes;
  };
  for (const Case& c : {Case{"default", 0.05, {false, false, true}}, Case{"default", 0.05, {true, false, true}},
                        Case{"shear2d_walls", NAN, {false, false, true}}}) {
    const std::string h5 = dir + "/pipe_" + c.scene + ".h5";
    run_short(c.scene, 4.0, 0.5, h5);
    const std::vector<Snapshot> frames = read_h5md(h5);
    ASSERT_GE(frames.size(), 8u);
    export_lammps(frames, dir + "/pipe.lammpstrj", dir + "/pipe.local");

    AnalyzeOptions o;
    o.axes = c.axes;
    o.blocks = 4;
    o.bootstrap.resamples = 50;
    o.inputs = {{h5, ""}};
    const AnalyzeResult from_h5 = analyze(o);
    o.inputs = {{dir + "/pipe.lammpstrj", dir + "/pipe.local"}};
    o.dimension = 2;
    o.le_shear_rate = c.shear_rate;
    const AnalyzeResult from_dump = analyze(o);
    EXPECT_EQ(from_h5.frames, from_dump.frames);
    expect_same_fields(from_h5.fields, from_dump.fields, c.scene);
    if (std::isfinite(from_h5.fit.c_mu)) {
      EXPECT_NEAR(from_h5.fit.c_mu, from_dump.fit.c_mu, 1e-12) << c.scene;
    }
  }
}

// A 2D run written as LAMMPS writes 2D (the x-y plane: y and z exchanged, the box's y edge the
// flow's z) and read back with plane_xy gives the same fields as the H5MD file.
TEST(Pipeline, LammpsXyPlaneIsMappedToXz) {
  const std::string dir = ::testing::TempDir();
  const std::string h5 = dir + "/pipe_xy.h5";
  run_short("shear2d_walls", 3.0, 0.5, h5);
  std::vector<Snapshot> frames = read_h5md(h5);
  for (Snapshot& s : frames) {
    for (auto* v : {&s.position, &s.velocity})
      for (Vec3& x : *v) x = to_lammps_frame(x, 2);
    for (Vec3& w : s.omega) w = to_lammps_frame_pseudo(w, 2);
    for (auto& c : s.contacts) c.force = to_lammps_frame(c.force, 2), c.branch = to_lammps_frame(c.branch, 2);
    s.box.lo = to_lammps_frame(s.box.lo, 2);
    s.box.length = to_lammps_frame(s.box.length, 2);
    std::swap(s.box.periodic[1], s.box.periodic[2]);
  }
  export_lammps(frames, dir + "/pipe_xy.lammpstrj", dir + "/pipe_xy.local");
  AnalyzeOptions o;
  o.blocks = 2;
  o.bootstrap.resamples = 20;
  o.inputs = {{h5, ""}};
  const AnalyzeResult a = analyze(o);
  o.inputs = {{dir + "/pipe_xy.lammpstrj", dir + "/pipe_xy.local"}};
  o.plane_xy = true;
  const AnalyzeResult b = analyze(o);
  EXPECT_EQ(b.fields.dimension, 2);
  expect_same_fields(a.fields, b.fields, "x-y plane");
}

TEST(Pipeline, TimeWindowAndEverySelectFrames) {
  const std::string h5 = ::testing::TempDir() + "/pipe_window.h5";
  run_short("default", 4.0, 0.5, h5);
  AnalyzeOptions o;
  o.inputs = {{h5, ""}};
  o.t_from = 1.9;
  o.t_to = 3.1;
  const AnalyzeResult r = analyze(o);
  EXPECT_EQ(r.frames, 3u);  // t = 2, 2.5, 3
  EXPECT_NEAR(r.t_first, 2.0, 2e-3);  // frames fall on whole steps: within a dt (1.2e-3) of 2
  o.every = 2;
  EXPECT_EQ(analyze(o).frames, 2u);  // t = 2, 3
  o.t_from = 100;
  EXPECT_THROW(analyze(o), std::invalid_argument);
}

TEST(Pipeline, CommandWritesFieldsAndDocumentedSummary) {
  const std::string dir = ::testing::TempDir() + "/pipe_cli";
  const std::string h5 = ::testing::TempDir() + "/pipe_cli.h5";
  run_short("default", 4.0, 0.5, h5);
  const std::string bin = DEMCHECK_BINARY;
  const int rc = std::system((bin + " analyze " + h5 + " -o " + dir + " --axes xz --width 2 --blocks 4 > " + dir +
                              ".log 2>&1").c_str());
  ASSERT_EQ(rc, 0);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  std::ifstream doc(std::string(DEMCHECK_SOURCE_DIR) + "/docs/summary_keys.md");
  const std::string docs((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  for (const auto& [key, value] : j.items()) EXPECT_NE(docs.find("`" + key + "`"), std::string::npos) << key << " is not documented";
  EXPECT_EQ(j["grid"]["axes"], "xz");
  EXPECT_EQ(j["frames"], H5mdReader(h5).frames());
  EXPECT_TRUE(std::ifstream(dir + "/fields.h5").good());
  // the defaults of the yield metrics' binning (docs/summary_keys.md) ...
  EXPECT_EQ(j["yield_nbins"], 20);
  EXPECT_EQ(j["yield_min_count"], 10);
  EXPECT_EQ(j["yield_plateau_bins"], 2);
  // ... and the options that change them reach the metrics
  ASSERT_EQ(std::system((bin + " analyze " + h5 + " -o " + dir + "_yield --axes z --width 1 --blocks 4 --yield-bins 7 " +
                         "--yield-min-count 3 --yield-plateau-bins 1 > " + dir + "_yield.log 2>&1").c_str()),
            0);
  const nlohmann::json y = nlohmann::json::parse(std::ifstream(dir + "_yield/summary.json"));
  EXPECT_EQ(y["yield_nbins"], 7);
  EXPECT_EQ(y["yield_min_count"], 3);
  EXPECT_EQ(y["yield_plateau_bins"], 1);

  // Bad input: exit code 2 and a message.
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " analyze " + h5 + " --yield-bins 0 -o " + dir + " > /dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(
      WEXITSTATUS(std::system((bin + " analyze " + h5 + " --max-fixed-fraction 1.5 -o " + dir + " > /dev/null 2>&1").c_str())),
      2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " analyze /nonexistent.h5 -o " + dir + " > /dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " analyze " + h5 + " --axes q -o " + dir + " > /dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((bin + " analyze " + h5 + " --axes y -o " + dir + " > /dev/null 2>&1").c_str())), 2);
}
