// SPDX-License-Identifier: MIT
// `mpirun -np 2 demcheck sweep`: both ranks run members, rank 0 collects, and a second call skips
// everything. Skipped when demcheck was built without MPI or mpirun is missing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/sweep/sweep_mpi.hpp"
#include "verification/golden/tiny_regime.hpp"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(SweepMpi, TwoRanksShareTheMembersAndRankZeroCollects) {
  if (!demcheck::sweep_mpi_available()) GTEST_SKIP() << "built without MPI (libopenmpi-dev)";
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun on PATH";
  const fs::path root = fs::path(::testing::TempDir()) / "sweep_mpi";
  fs::remove_all(root);
  fs::create_directories(root);
  // A machine whose OpenMPI cannot start two ranks at all (no shared memory, a container without
  // a usable network stack) says so here, and the test is skipped with its words, not failed.
  const std::string probe = "OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --allow-run-as-root -np 2 true > " +
                            (root / "probe").string() + " 2>&1";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "mpirun cannot start 2 ranks here:\n" << slurp(root / "probe");
  const std::string scene = demcheck::test::tiny_regime(root) + "/scene.yaml";
  std::ofstream(root / "s.yaml") << "sweep: tiny_mpi\nscene: " << scene
                                 << "\nvary:\n  drive.mean_shear_rate: [0.1, 0.2, 0.3, 0.4]\n"
                                    "analysis: {from: 3, axes: z, width: 1.0, blocks: 4, resamples: 20}\n";
  // OpenMPI refuses root without --allow-run-as-root; --oversubscribe lets 2 ranks share fewer
  // cores; leak checking is off because OpenMPI's own allocations outlive MPI_Finalize.
  const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --allow-run-as-root "
                          "-np 2 " + std::string(DEMCHECK_BINARY) + " sweep " + (root / "s.yaml").string() + " -o " +
                          (root / "out").string() + " > " + (root / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(root / "log");
  const std::string log = slurp(root / "log");
  EXPECT_NE(log.find("over 2 MPI ranks"), std::string::npos) << log;
  EXPECT_NE(log.find("started on rank 0"), std::string::npos) << log;
  EXPECT_NE(log.find("started on rank 1"), std::string::npos) << log;
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "out" / "sweep.json"));
  ASSERT_EQ(j["members"].size(), 4u);
  for (const auto& m : j["members"]) EXPECT_EQ(m["status"], "done") << m.dump();
  EXPECT_EQ(j["pooled"]["members_analysed"], 4);
  // Again: every member is skipped, on every rank.
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(root / "log");
  const nlohmann::json k = nlohmann::json::parse(slurp(root / "out" / "sweep.json"));
  for (const auto& m : k["members"]) EXPECT_EQ(m["status"], "skipped (done before)") << m.dump();
  EXPECT_EQ(k["pooled"]["c_mu"], j["pooled"]["c_mu"]) << "the same runs give the same pooled c_mu";
}
