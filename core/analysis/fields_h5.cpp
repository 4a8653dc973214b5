// SPDX-License-Identifier: MIT
// The analysis fields file: every per-cell quantity as one dataset [nz][ny][nx] (vectors + [3],
// tensors + [3][3]), with its meaning in a "description" attribute, and the summary as JSON text.
#include <hdf5.h>

#include <cstdio>

#include "core/analysis/analyze.hpp"
#include "core/io/hdf5_handle.hpp"
#include "core/io/io_error.hpp"
#include "core/util/provenance.hpp"

namespace demcheck {
namespace {

std::vector<hsize_t> dims(const GridSpec& g, std::vector<hsize_t> inner = {}) {
  std::vector<hsize_t> d = {hsize_t(g.cells[2]), hsize_t(g.cells[1]), hsize_t(g.cells[0])};
  d.insert(d.end(), inner.begin(), inner.end());
  return d;
}

void put_flat(hid_t loc, const GridSpec& g, const std::string& name, const std::vector<double>& flat,
              std::vector<hsize_t> inner, const char* what) {
  h5::write_array(loc, name, dims(g, std::move(inner)), flat.data());
  h5::Dataset d = h5::open_dataset(loc, name);
  h5::write_attribute(d.id(), "description", what);
}

void put(hid_t loc, const GridSpec& g, const std::string& name, const std::vector<double>& v, const char* what) {
  put_flat(loc, g, name, v, {}, what);
}

void put(hid_t loc, const GridSpec& g, const std::string& name, const std::vector<bool>& v, const char* what) {
  put_flat(loc, g, name, std::vector<double>(v.begin(), v.end()), {}, what);
}

// Vectors and 3x3 tensors, stored row-major after the cell index.
template <class M>
void put(hid_t loc, const GridSpec& g, const std::string& name, const std::vector<M>& v, const char* what) {
  std::vector<double> x;
  x.reserve(M::SizeAtCompileTime * v.size());
  for (const M& e : v)
    for (int a = 0; a < M::RowsAtCompileTime; ++a)
      for (int b = 0; b < M::ColsAtCompileTime; ++b) x.push_back(e(a, b));
  std::vector<hsize_t> inner = {hsize_t(M::RowsAtCompileTime)};
  if (M::ColsAtCompileTime > 1) inner.push_back(hsize_t(M::ColsAtCompileTime));
  put_flat(loc, g, name, x, inner, what);
}

}  // namespace

void write_fields_h5(const std::string& path, const Fields& f, const LocalRheology& r, const nlohmann::json& summary) {
  h5::File file = h5::create_file(path + ".part");
  const GridSpec& g = f.grid;
  {
    h5::Group grid = h5::create_group(file.id(), "grid");
    for (int a = 0; a < 3; ++a) {
      std::vector<double> c(g.cells[a]);
      for (int i = 0; i < g.cells[a]; ++i) c[i] = g.center(g.index(a == 0 ? i : 0, a == 1 ? i : 0, a == 2 ? i : 0))[a];
      const std::string name(1, "xyz"[a]);
      h5::write_array(grid.id(), name, {hsize_t(c.size())}, c.data());
    }
    h5::write_attribute(grid.id(), "gridded", std::vector<int>{g.gridded[0], g.gridded[1], g.gridded[2]});
    h5::write_array(grid.id(), "lo", {3}, g.lo.data());
    if (!g.z_edges.empty())  // layers of variable thickness
      h5::write_array(grid.id(), "z_edges", {hsize_t(g.z_edges.size())}, g.z_edges.data());
    h5::write_array(grid.id(), "hi", {3}, g.hi.data());
    h5::write_array(grid.id(), "width", {3}, g.width.data());
    h5::write_attribute(grid.id(), "cutoff_widths", g.cutoff);
    h5::write_attribute(grid.id(), "dimension", f.dimension);
    h5::write_attribute(grid.id(), "diameter", f.diameter);
    h5::write_attribute(grid.id(), "particle_density", f.particle_density);
    h5::write_attribute(grid.id(), "frames", int(f.frames));
    h5::write_attribute(grid.id(), "note",
                        "cell centres per axis; datasets are [nz][ny][nx] cell averages of the Gaussian-kernel "
                        "fields; an axis that is not gridded is averaged over the whole box");
  }
  {
    h5::Group fl = h5::create_group(file.id(), "fields");
    const hid_t id = fl.id();
    put(id, g, "rho", f.rho, "mass density");
    put(id, g, "phi", f.phi, "solid volume fraction (2D: 2/3 of the area fraction)");
    put(id, g, "velocity", f.velocity, "mass-weighted mean velocity p/rho");
    put(id, g, "grad_v", f.grad_v, "velocity gradient, [a][b] = d_a V_b (kernel-weighted linear fit)");
    put(id, g, "strain_rate", f.strain_rate, "eps_ab = d_a V_b + d_b V_a (no 1/2)");
    put(id, g, "gdot", f.gdot, "shear rate sqrt(sum eps^d_ab eps^d_ab / 2)");
    put(id, g, "contact_stress", f.contact_stress, "P^c, compressive-positive, branch-vector line integral");
    put(id, g, "kinetic_stress", f.kinetic_stress, "P^k, fluctuation about the mean field at the grain (Artoni-Richard)");
    put(id, g, "temperature", f.temperature, "granular temperature T = tr P^k / (rho D)");
    put(id, g, "grad_T", f.grad_T, "gradient of T (finite differences along the gridded axes)");
    put(id, g, "samples", f.samples, "effective number of grain samples in the kernel (sum w)^2 / sum w^2");
    put(id, g, "fixed_fraction", f.fixed_fraction, "share of rho from fixed (glued) grains");
  }
  {
    h5::Group rh = h5::create_group(file.id(), "rheology");
    const hid_t id = rh.id();
    put(id, g, "mu", r.mu, "Mohr-Coulomb friction coefficient of the contact stress");
    put(id, g, "Pe", r.pe, "Peclet number gdot d / sqrt(T)");
    put(id, g, "M", r.m, "temperature gradient number d |grad T| / T");
    put(id, g, "I", r.inertial, "inertial number gdot d / sqrt(P^c / rho_p)");
    put(id, g, "I_nu", r.viscous, "viscous number eta_f gdot / P^c");
    put(id, g, "K", r.viscoinertial, "viscoinertial number sqrt(I^2 + 5 I_nu)");
    put(id, g, "St", r.stokes, "Stokes number rho_p gdot d^2 / eta_f");
    put(id, g, "lambda", r.mean_free_path, "mean free path lambda(phi)");
    put(id, g, "P", r.pressure, "contact pressure tr(P^c) / D");
    put(id, g, "Pxx_over_Pzz", r.pxx_over_pzz, "P_xx / P_zz of the total stress P^c + P^k");
    put(id, g, "fluidity", r.fluidity, "rescaled fluidity gdot d / (mu sqrt T)");
    put(id, g, "valid", r.valid, "1 where the numbers are finite, the contact stress compressive and lambda < d");
    put(id, g, "closed", r.closed, "1 where valid and (Pe >= 0.49 or M >= 0.7)");
  }
  {
    h5::Group pa = h5::create_group(file.id(), "parameters");
    h5::write_string_dataset(pa.id(), "summary", summary.dump(2));
    h5::Group pv = h5::create_group(pa.id(), "provenance");
    for (const auto& [k, v] : provenance()) h5::write_attribute(pv.id(), k, v);
  }
  file.reset();
  if (std::rename((path + ".part").c_str(), path.c_str()) != 0) throw IoError(path + ": cannot rename from .part");
}

}  // namespace demcheck
