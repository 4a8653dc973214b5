// SPDX-License-Identifier: MIT
// A tiny golden regime (60 grains in a pressure-wall shear cell, 8 time units, seeds 5-14) in
// a scratch folder, so that the golden mechanism tests take seconds. Ten seeds, as the shipped
// regimes have: with two, the tolerance (a t_1 quantile) would be too wide to catch anything.
// Returns the regime folder.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace demcheck::test {

inline std::string tiny_regime(const std::filesystem::path& root, const std::string& extra_golden_keys = "") {
  const std::filesystem::path dir = root / "tiny";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << "scene: tiny\ndimension: 2\ndomain: {size: [12, 16], periodic: [x]}\n"
                                       "particles: {shape: disk, count: 60, diameter: {mean: 1.0, spread: 0.2}, seed: 5}\n"
                                       "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.1}\n"
                                       "  tangential: {law: history, friction: 0.4}\n"
                                       "walls:\n  - {type: glued, side: bottom, thickness: 2.0}\n"
                                       "  - {type: glued, side: top, thickness: 2.0, pressure: 1.0}\n"
                                       "drive: {mean_shear_rate: 0.2}\n"
                                       "time: {dt_over_tc: 0.02, duration: 8}\noutput: {every: 0.5}\n";
  std::ofstream(dir / "golden.yaml") << "regime: tiny\n" << extra_golden_keys
                                     << "sizes:\n  ci: {scene: scene.yaml, seeds: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14]}\n"
                                        "analysis: {from: 3, axes: z, width: 1.0, blocks: 4, resamples: 20}\n";
  std::filesystem::remove(dir / "tolerances.yaml");
  std::filesystem::remove(dir / "reference.json");
  return dir.string();
}

}  // namespace demcheck::test
