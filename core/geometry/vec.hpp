// SPDX-License-Identifier: MIT
// Fixed-size vectors used everywhere in the core. Every position, velocity and force is a 3-vector;
// 2D scenes move in the x-z plane (y components stay exactly zero, rotation is about y only).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace demcheck {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace demcheck
