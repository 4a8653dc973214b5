// SPDX-License-Identifier: MIT
// The dump local reader against the real LAMMPS binary (/usr/bin/lmp, skipped when absent): the
// force sign and ids of gran/hooke/history contacts with newton on and off, and the Lees-Edwards
// tilt convention.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/lammps_dump.hpp"
#include "core/io/lammps_local.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::slurp;
using testing_io::ScratchDir;

std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}
// ---- real LAMMPS ---------------------------------------------------------------------------------

constexpr const char* kLmp = "/usr/bin/lmp";
constexpr double kKn = 1000.0;  // pair_style gran/hooke/history kn (force per overlap)

// Writes in.lmp (three spheres, `body` places them and sets the box), runs LAMMPS in `dir`.
void run_lammps(const ScratchDir& dir, const std::string& body, const std::string& newton) {
  write_text(dir.file("in.lmp"),
             "units si\natom_style sphere\nnewton " + newton + "\ncomm_modify vel yes\n" + body +
                 "set atom 1 diameter 1.0 density 1000\nset atom 2 diameter 0.8 density 1000\n"
                 "set atom 3 diameter 0.6 density 1000\n"
                 "velocity all set 0 0 0\nset atom 2 vx 0.0 vy 0.5 vz 0.2\nset atom 3 vx 0.1 vy -0.3 vz 0.4\n"
                 "set atom 1 omega 1 2 3\n"
                 "pair_style gran/hooke/history 1000.0 NULL 0.0 NULL 0.5 0\npair_coeff * *\n"
                 "timestep 1e-4\nfix 1 all nve/sphere\n"
                 "compute pid all property/local patom1 patom2 cutoff radius\n"
                 "compute pf all pair/local dist fx fy fz p1 p2 p3 cutoff radius\n"
                 "dump a all custom 1 atoms.dump id type radius mass x y z vx vy vz omegax omegay omegaz fx fy fz\n"
                 "dump_modify a time yes format float %.17g sort id\n"
                 "dump c all local 1 contacts.dump c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] "
                 "c_pf[6] c_pf[7]\n"
                 "dump_modify c time yes format float %.17g\nrun 3\n");
  std::string out;
  const int rc = testing_io::run_command(
      "cd '" + dir.path().string() + "' && " + kLmp + " -in in.lmp -log log.lammps -screen none 2>&1", &out);
  ASSERT_EQ(rc, 0) << out << slurp(dir.file("log.lammps"));
}

// The per-atom force columns (fx fy fz, the last three) of each frame of atoms.dump, by id.
std::vector<std::map<std::int64_t, Vec3>> atom_forces(const std::string& path) {
  std::vector<std::map<std::int64_t, Vec3>> frames;
  std::ifstream in(path);
  bool rows = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM:", 0) == 0) {
      rows = line.rfind("ITEM: ATOMS", 0) == 0;
      if (rows) frames.emplace_back();
    } else if (rows) {
      std::istringstream row(line);
      const std::vector<double> v{std::istream_iterator<double>(row), std::istream_iterator<double>()};
      const std::size_t f = v.size() - 3;
      frames.back().emplace(static_cast<std::int64_t>(v.at(0)), Vec3(v.at(f), v.at(f + 1), v.at(f + 2)));
    }
  }
  return frames;
}

// Checks every contact against the Hooke law kn (r1 + r2 - |b|) b/|b| on id1, with b = x_id1 - x_id2
// from `branch_of`, and the per-atom forces against the sum of the contact forces.
template <class Branch>
void check_against_hooke(const ScratchDir& dir, std::size_t contacts_per_frame, Branch branch_of) {
  LammpsLocalColumns normal_only;
  normal_only.force_tangential = {};
  const std::vector<Snapshot> total = read_lammps(dir.file("atoms.dump"), dir.file("contacts.dump"));
  const std::vector<Snapshot> normal = read_lammps(dir.file("atoms.dump"), dir.file("contacts.dump"), normal_only);
  const auto per_atom = atom_forces(dir.file("atoms.dump"));
  ASSERT_EQ(total.size(), 4u);
  ASSERT_EQ(per_atom.size(), 4u);
  double tangential = 0.0;
  for (std::size_t k = 0; k < total.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(total[k].step));
    const Snapshot& s = total[k];
    EXPECT_EQ(s.step, static_cast<std::int64_t>(k));
    EXPECT_NEAR(s.time, 1e-4 * static_cast<double>(k), 1e-18);
    EXPECT_NEAR(s.mass[0], 1000.0 * M_PI / 6.0, 1e-9) << "rmass of a 1 m sphere at 1000 kg/m^3";
    ASSERT_EQ(s.contacts.size(), contacts_per_frame);
    std::map<std::int64_t, Vec3> sum;
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      const SnapshotContact &t = s.contacts[c], &n = normal[k].contacts[c];
      const auto at = [&](std::int64_t id) { return s.position[static_cast<std::size_t>(id - 1)]; };
      const Vec3 b = branch_of(s, at(t.i), at(t.j));
      const double r = b.norm(), delta = s.radius[static_cast<std::size_t>(t.i - 1)] +
                                         s.radius[static_cast<std::size_t>(t.j - 1)] - r;
      ASSERT_GT(delta, 0.0);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(t.branch[a], b[a], 1e-12);
        EXPECT_NEAR(n.force[a], kKn * delta * b[a] / r, 1e-9 * kKn * delta) << "pair " << t.i << " " << t.j;
      }
      EXPECT_NEAR(t.overlap, delta, 1e-12);
      if (k == 0) {
        EXPECT_EQ(t.force, n.force) << "no tangential force before the first step";
      }
      tangential = std::max(tangential, (t.force - n.force).norm());
      sum.try_emplace(t.i, Vec3::Zero()).first->second += t.force;  // (Eigen leaves Vec3() unset)
      sum.try_emplace(t.j, Vec3::Zero()).first->second -= t.force;
    }
    for (const auto& [id, f] : per_atom[k]) {
      const Vec3 mine = sum.count(id) != 0 ? sum.at(id) : Vec3::Zero();
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(mine[a], f[a], 1e-9 * kKn) << "atom " << id;
    }
  }
  EXPECT_GT(tangential, 1e-3) << "the check of fx fy fz + p1 p2 p3 needs a tangential force";
}

TEST(LammpsLocalRealLammps, GranularHookeForceSignAndIds) {
  if (!std::filesystem::exists(kLmp)) GTEST_SKIP() << kLmp << " not installed";
  for (const char* newton : {"on", "off"}) {
    SCOPED_TRACE(std::string("newton ") + newton);
    ScratchDir dir;
    // 1-2 touch across the periodic x face, 1-3 inside the box
    run_lammps(dir,
               "boundary p f f\nregion box block 0 4 -2 2 -2 2\ncreate_box 1 box\n"
               "create_atoms 1 single 0.2 0.0 0.0\ncreate_atoms 1 single 3.9 0.3 0.1\n"
               "create_atoms 1 single 0.9 0.1 -0.2\n",
               newton);
    if (HasFatalFailure()) return;
    // each pair once; newton off lists the cross-face pair as (2, 1), the force then acts on 2
    const std::vector<Snapshot> f = read_lammps(dir.file("atoms.dump"), dir.file("contacts.dump"));
    for (const Snapshot& s : f)
      for (const SnapshotContact& c : s.contacts) {
        const std::int64_t lo = std::min(c.i, c.j), hi = std::max(c.i, c.j);
        EXPECT_TRUE(lo == 1 && (hi == 2 || hi == 3)) << c.i << " " << c.j;
      }
    EXPECT_EQ(f[0].contacts[1].i, std::string(newton) == "on" ? 1 : 2) << "the order seen with LAMMPS 29 Sep 2021";
    check_against_hooke(dir, 2, [](const Snapshot&, const Vec3& a, const Vec3& b) {
      Vec3 d = a - b;
      d.x() -= 4.0 * std::nearbyint(d.x() / 4.0);
      return d;
    });
  }
}

TEST(LammpsLocalRealLammps, LeesEdwardsTiltMatchesLammps) {
  if (!std::filesystem::exists(kLmp)) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  // tilt xz = 1.3: the image of 2 above z sits at x2 + (1.3, 0, 4), touching 1 near the top; the
  // image of 1 below z sits at x1 - (1.3, 0, 4)
  run_lammps(dir,
             "boundary p p p\nregion box prism 0 4 -2 2 -2 2 0 1.3 0\ncreate_box 1 box\n"
             "create_atoms 1 single 1.8 0.0 1.8\ncreate_atoms 1 single 0.7 0.1 -1.9\n"
             "create_atoms 1 single 3.5 0.0 0.0\n",
             "on");
  if (HasFatalFailure()) return;
  check_against_hooke(dir, 1, [](const Snapshot& s, const Vec3& a, const Vec3& b) {
    EXPECT_EQ(s.box.le_offset, 1.3);
    return Vec3(a - b - (a.z() > b.z() ? 1.0 : -1.0) * Vec3(1.3, 0.0, 4.0));
  });
}

}  // namespace
}  // namespace demcheck
