// SPDX-License-Identifier: MIT
#include "core/io/checkpoint.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "core/io/hdf5_handle.hpp"
#include "core/io/io_error.hpp"

namespace demcheck {
namespace {

// 2: the near list's schedule (x_at_near, scalars 8 and 9); 3: its adapted skin (scalars 10-13)
constexpr int kVersion = 3;

// Written from the vector's own storage (rows of three packed doubles): no copy, so a checkpoint
// of a large system adds no transient 24 bytes a particle per array to the run's peak memory.
void put(hid_t loc, const std::string& name, const std::vector<Vec3>& v) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 rows are three packed doubles");
  h5::write_array(loc, name, {hsize_t(v.size()), 3}, v.empty() ? nullptr : v.data()->data());
}

void put(hid_t loc, const std::string& name, const std::vector<double>& v, hsize_t cols = 1) {
  h5::write_array(loc, name, cols == 1 ? std::vector<hsize_t>{hsize_t(v.size())}
                                       : std::vector<hsize_t>{hsize_t(v.size() / cols), cols},
                  v.data());
}

std::vector<Vec3> get_vecs(hid_t loc, const std::string& name, std::size_t expect, const std::string& path) {
  std::vector<hsize_t> dims;
  const std::vector<double> f = h5::read_array(loc, name, &dims);
  if (f.size() != 3 * expect)
    throw IoError(path + ":/" + name + ": expected " + std::to_string(expect) + " rows of 3, the system has a different size");
  std::vector<Vec3> out(expect);
  for (std::size_t i = 0; i < expect; ++i) out[i] = Vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return out;
}

}  // namespace

void write_checkpoint(const std::string& path, const std::string& scene_text, const System& s,
                      const std::vector<double>& sampler) {
  const std::string tmp = path + ".part";
  {
    h5::File file = h5::create_file(tmp);
    const hid_t r = file.id();
    h5::write_attribute(r, "demcheck_checkpoint_version", kVersion);
    h5::write_string_dataset(r, "scene", scene_text);
    const VerletList::NearAdaptation a = s.list.near_adaptation();
    const std::vector<double> scalars = {s.time, double(s.step), s.time0, double(s.step0), s.dt, s.box.le_offset,
                                         s.list.accumulated_offset(), double(s.list.builds()),
                                         s.list.near_reference_offset(), double(s.list.near_refreshes()),
                                         a.near_skin, double(a.age), double(a.extra), double(a.pairs_at_build)};
    put(r, "scalars", scalars);
    const Particles& p = s.particles;
    put(r, "x", p.x);
    put(r, "v", p.v);
    put(r, "omega", p.omega);
    put(r, "f", p.f);
    put(r, "torque", p.torque);
    put(r, "f_prev", s.f_prev);
    put(r, "t_prev", s.t_prev);
    std::vector<double> groups;
    for (const RigidGroup& g : s.groups)
      groups.insert(groups.end(), {g.velocity.x(), g.velocity.y(), g.velocity.z(), g.force.x(), g.force.y(),
                                   g.force.z(), g.z});
    put(r, "groups", groups, 7);
    std::vector<double> walls;
    for (const Wall& w : s.walls)
      walls.insert(walls.end(), {w.point.x(), w.point.y(), w.point.z(), w.velocity.x(), w.velocity.y(),
                                 w.velocity.z(), w.force.x(), w.force.y(), w.force.z()});
    put(r, "walls", walls, 9);
    // From the list's own storage, as 32-bit integers (older checkpoints hold doubles; both read
    // back as doubles): a copy as doubles took 16 bytes a pair, 100 MB for 1e6 spheres with growth.
    static_assert(sizeof(Pair) == 2 * sizeof(std::int32_t), "a pair is two packed 32-bit indices");
    const std::vector<Pair>& pairs = s.list.pairs();
    h5::write_array(r, "pairs", {hsize_t(pairs.size()), 2}, pairs.empty() ? nullptr : &pairs.data()->first);
    put(r, "x_at_build", s.list.reference_positions());
    put(r, "x_at_near", s.list.near_reference_positions());
    put(r, "pair_history", s.pair_history);
    std::vector<Vec3> wh;
    for (const auto& w : s.wall_history) wh.insert(wh.end(), w.begin(), w.end());
    put(r, "wall_history", wh);
    for (const auto& t : s.terms)
      if (const std::vector<double> st = t->state(); !st.empty()) put(r, "term_" + t->name(), st);
    if (!sampler.empty()) put(r, "contact_stress_sums", sampler);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw IoError(path + ": cannot rename the checkpoint into place");
}

std::string checkpoint_scene_text(const std::string& path) {
  h5::File file = h5::open_file(path);
  if (!h5::has_attribute(file.id(), "demcheck_checkpoint_version"))
    throw IoError(path + ": not a demcheck checkpoint (no demcheck_checkpoint_version attribute)");
  return h5::read_string_dataset(file.id(), "scene");
}

std::vector<double> checkpoint_sampler_state(const std::string& path) {
  h5::File file = h5::open_file(path);
  if (!h5::exists(file.id(), "contact_stress_sums")) return {};
  return h5::read_array(file.id(), "contact_stress_sums");
}

void restore_checkpoint(const std::string& path, System& s) {
  h5::File file = h5::open_file(path);
  const hid_t r = file.id();
  const std::vector<int> version = h5::read_int_attribute(r, "demcheck_checkpoint_version");
  // Version 1 had no near list (the list is then checked in full until its next refilter), version
  // 2 no adapted near skin (it restarts from its initial value).
  if (version.empty() || version[0] < 1 || version[0] > kVersion) throw IoError(path + ": checkpoint version not understood");
  const std::size_t n_scalars = version[0] == 1 ? 8 : version[0] == 2 ? 10 : 14;
  const std::vector<double> sc = h5::read_array(r, "scalars");
  if (sc.size() != n_scalars) throw IoError(fmt::format("{}:/scalars: expected {} values", path, n_scalars));
  s.time = sc[0];
  s.step = long(sc[1]);
  s.time0 = sc[2];
  s.step0 = long(sc[3]);
  s.dt = sc[4];
  s.box.le_offset = sc[5];
  if (s.compress.active()) s.box.length = s.compress.length_at(s.time);  // a function of time alone
  Particles& p = s.particles;
  const std::size_t n = p.size();
  p.x = get_vecs(r, "x", n, path);
  p.v = get_vecs(r, "v", n, path);
  p.omega = get_vecs(r, "omega", n, path);
  p.f = get_vecs(r, "f", n, path);
  p.torque = get_vecs(r, "torque", n, path);
  s.f_prev = get_vecs(r, "f_prev", n, path);
  s.t_prev = get_vecs(r, "t_prev", n, path);
  const std::vector<double> g = h5::read_array(r, "groups");
  if (g.size() != 7 * s.groups.size()) throw IoError(path + ":/groups: the scene has a different number of glued groups");
  for (std::size_t k = 0; k < s.groups.size(); ++k) {
    const double* e = &g[7 * k];
    s.groups[k].velocity = Vec3(e[0], e[1], e[2]);
    s.groups[k].force = Vec3(e[3], e[4], e[5]);
    s.groups[k].z = e[6];
  }
  const std::vector<double> w = h5::read_array(r, "walls");
  if (w.size() != 9 * s.walls.size()) throw IoError(path + ":/walls: the scene has a different number of walls");
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const double* e = &w[9 * k];
    s.walls[k].point = Vec3(e[0], e[1], e[2]);
    s.walls[k].velocity = Vec3(e[3], e[4], e[5]);
    s.walls[k].force = Vec3(e[6], e[7], e[8]);
  }
  const std::vector<double> pr = h5::read_array(r, "pairs");
  std::vector<Pair> pairs(pr.size() / 2);
  for (std::size_t k = 0; k < pairs.size(); ++k) pairs[k] = {std::int32_t(pr[2 * k]), std::int32_t(pr[2 * k + 1])};
  const std::vector<double> xb = h5::read_array(r, "x_at_build");
  std::vector<Vec3> x_at_build(xb.size() / 3);
  for (std::size_t k = 0; k < x_at_build.size(); ++k) x_at_build[k] = Vec3(xb[3 * k], xb[3 * k + 1], xb[3 * k + 2]);
  const std::vector<double> ph = h5::read_array(r, "pair_history");
  s.pair_history.resize(ph.size() / 3);
  for (std::size_t k = 0; k < s.pair_history.size(); ++k) s.pair_history[k] = Vec3(ph[3 * k], ph[3 * k + 1], ph[3 * k + 2]);
  for (const auto& t : s.terms) {
    if (t->state().empty()) continue;
    if (!h5::exists(r, "term_" + t->name()))
      throw IoError(path + ": no /term_" + t->name() + " (the state of the scene's " + t->name() + " term)");
    t->restore(h5::read_array(r, "term_" + t->name()));
  }
  const std::vector<double> wh = h5::read_array(r, "wall_history");
  s.wall_history.assign(s.walls.size(), std::vector<Vec3>());
  if (!wh.empty()) {
    if (wh.size() != 3 * n * s.walls.size()) throw IoError(path + ":/wall_history: size does not match the system");
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
      s.wall_history[k].resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double* e = &wh[3 * (k * n + i)];
        s.wall_history[k][i] = Vec3(e[0], e[1], e[2]);
      }
    }
  }
  std::vector<Vec3> x_at_near;
  if (n_scalars >= 10) {
    const std::vector<double> xn = h5::read_array(r, "x_at_near");
    if (!xn.empty() && xn.size() != 3 * n) throw IoError(path + ":/x_at_near: size does not match the system");
    for (std::size_t k = 0; 3 * k < xn.size(); ++k) x_at_near.emplace_back(xn[3 * k], xn[3 * k + 1], xn[3 * k + 2]);
  }
  VerletList::NearAdaptation adapted{};
  if (n_scalars == 14) {
    adapted = {sc[10], long(sc[11]), long(sc[12]), long(sc[13])};
    if (!(adapted.near_skin > 0 && adapted.near_skin <= s.list.skin()) || adapted.age < 0 || adapted.extra < 0 ||
        adapted.pairs_at_build < 0)
      throw IoError(path + ":/scalars: the near list's adapted skin or its counts are out of range");
  }
  s.list.restore(std::move(pairs), std::move(x_at_build), sc[6], long(sc[7]), std::move(x_at_near),
                 n_scalars >= 10 ? sc[8] : 0.0, n_scalars >= 10 ? long(sc[9]) : 0, n_scalars == 14 ? &adapted : nullptr);
  s.v_force = p.v;  // recomputed by every step before use
  s.omega_force = p.omega;
}

}  // namespace demcheck
