// SPDX-License-Identifier: MIT
#pragma once
#include "core/forces/force_term.hpp"
#include "core/geometry/vec.hpp"

namespace demcheck {

// Uniform gravity: F_i = m_i g on every free particle (any direction; x-z plane in 2D).
class Gravity final : public ForceTerm {
 public:
  explicit Gravity(const Vec3& g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  void apply(System& sys) override;
  const Vec3& g() const { return g_; }

 private:
  Vec3 g_;
};

}  // namespace demcheck
