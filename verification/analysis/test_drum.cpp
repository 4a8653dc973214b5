// SPDX-License-Identifier: MIT
// The drum observables (core/analysis/drum.hpp) on synthetic x-z fields whose answers are known:
// a bed of phi = 0.6 below a tilted line inside a circle, flowing downhill in a layer of known
// depth above a bed turning rigidly the other way.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/analysis/drum.hpp"

using namespace demcheck;

namespace {
constexpr double kCx = 10.5, kCz = 10.5, kR = 10.0;

// A 0.25-spaced x-z grid over the drum's box; the bed is every cell centre inside the circle and
// below z = kCz + b0 + slope (x - kCx); above `layer` (depth along the normal) it flows downhill at
// speed 1, below it moves uphill at 0.5.
struct Synthetic {
  Fields f;
  LocalRheology r;
};
Synthetic drum_fields(double slope, double b0, double layer) {
  Synthetic s;
  GridSpec& g = s.f.grid;
  g.gridded = {true, false, true};
  g.lo = Vec3(0, 0, 0);
  g.hi = Vec3(21, 1, 21);
  g.cells = {84, 1, 84};
  const std::size_t n = g.size();
  s.f.phi.assign(n, 0.0);
  // A cell no grain reaches has rho = 0 and NaN velocity (core/analysis/fields.hpp).
  s.f.velocity.assign(n, Vec3::Constant(std::nan("")));
  s.f.gdot.assign(n, 0.1);
  s.r.mu.assign(n, 0.4);
  s.r.pe.assign(n, 1.0);
  s.r.m.assign(n, 0.5);
  s.r.inertial.assign(n, 0.1);
  s.r.valid.assign(n, false);
  s.r.closed.assign(n, false);
  const double norm = std::sqrt(1 + slope * slope);
  const Vec3 downhill = Vec3(slope > 0 ? -1 : 1, 0, -std::fabs(slope)) / norm;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 c = g.center(k);
    const double surface = kCz + b0 + slope * (c.x() - kCx);
    if (std::hypot(c.x() - kCx, c.z() - kCz) >= kR || c.z() >= surface) continue;
    s.f.phi[k] = 0.6;
    const double depth = (surface - c.z()) / norm;  // distance below the line along its normal
    s.f.velocity[k] = depth < layer ? Vec3(downhill) : Vec3(-0.5 * downhill);
    s.r.valid[k] = s.r.closed[k] = true;
  }
  return s;
}
}  // namespace

// The surface is found to within the linear interpolation of a 0.25-cell step: the half-phi height
// of a sharp step sits at the cell boundary, 0.125 above or below the true line, so a column's
// height is off by at most 0.125 with a sign that alternates along the line; over the fitted
// 0.6 R = 6 on each side the slope is off by at most 0.125 / 6, 0.5 degrees at 35 degrees
// (tolerance 0.5 degrees). The layer depth is sampled every 0.5: within 0.5 of the true 2.5.
TEST(Drum, AngleOfReposeAndFlowingLayerOfASyntheticBed) {
  for (const double angle : {25.0, 35.0}) {
    const double slope = -std::tan(angle * M_PI / 180);
    const Synthetic s = drum_fields(slope, -2.0, 2.5);
    const DrumMetrics d = drum_metrics(s.f, s.r, DrumGeometry{kCx, kCz, kR});
    EXPECT_NEAR(d.angle_deg, angle, 0.5);
    EXPECT_NEAR(d.intercept, -2.0, 0.2);
    EXPECT_NEAR(d.bulk_phi, 0.6, 1e-12);
    EXPECT_GE(d.surface_points, 40u);
    EXPECT_NEAR(d.flowing_layer_depth, 2.5, 0.5);
    ASSERT_FALSE(d.profile.empty());
    std::size_t first = 0;
    while (first < d.profile.size() && !std::isfinite(d.profile[first].velocity_along)) ++first;
    ASSERT_LT(first, 2u) << "the profile starts at the surface";
    EXPECT_GT(d.profile[first].velocity_along, 0) << "the layer flows downhill";
    EXPECT_LT(d.profile.back().velocity_along, 0) << "the bed turns uphill";
    // The profile runs from the surface to within half a grain of the wall: the surface line is
    // 2 cos(angle) below the axis along its normal, so the last sample (every 0.5) lies within
    // 0.5 above the depth R - 0.5 - 2 cos(angle).
    EXPECT_NEAR(d.profile.back().depth, kR - 0.5 - 2.0 * std::cos(angle * M_PI / 180) - 0.25, 0.25);
  }
  // The other way round: a drum turning the other way tilts the surface the other way.
  const Synthetic s = drum_fields(std::tan(30 * M_PI / 180), -2.0, 2.5);
  EXPECT_NEAR(drum_metrics(s.f, s.r, DrumGeometry{kCx, kCz, kR}).angle_deg, 30.0, 0.5);
}

TEST(Drum, EmptyDrumAndWrongGridAreRefused) {
  Synthetic s = drum_fields(-0.7, -2.0, 2.5);
  for (double& p : s.f.phi) p = 0.0;
  EXPECT_THROW(drum_metrics(s.f, s.r, DrumGeometry{kCx, kCz, kR}), std::invalid_argument);
  Synthetic t = drum_fields(-0.7, -2.0, 2.5);
  t.f.grid.gridded = {false, false, true};
  EXPECT_THROW(drum_metrics(t.f, t.r, DrumGeometry{kCx, kCz, kR}), std::invalid_argument);
}

// Every key drum_json writes (and every key of a profile point) is documented in
// docs/summary_keys.md as `key`, and undefined values are null.
TEST(Drum, JsonKeysAreDocumentedAndNaNIsNull) {
  const Synthetic s = drum_fields(-0.7, -2.0, 2.5);
  const nlohmann::json j = drum_json(drum_metrics(s.f, s.r, DrumGeometry{kCx, kCz, kR}), DrumGeometry{kCx, kCz, kR});
  std::ifstream in(std::string(DEMCHECK_SOURCE_DIR) + "/docs/summary_keys.md");
  ASSERT_TRUE(in) << "docs/summary_keys.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  EXPECT_NE(doc.find("`drum`"), std::string::npos);
  for (const auto& [k, v] : j.items()) EXPECT_NE(doc.find("`" + k + "`"), std::string::npos) << "undocumented key " << k;
  ASSERT_FALSE(j.at("profile").empty());
  for (const auto& [k, v] : j.at("profile")[0].items())
    EXPECT_NE(doc.find("`" + k + "`"), std::string::npos) << "undocumented profile key " << k;
  EXPECT_EQ(j.dump().find("nan"), std::string::npos);
}
