// Tangent stiffness of one link: the derivative of the force on its first end, k·(L − L0)·d/L with
// d = X_b − X_a, with respect to d: k·[(1 − L0/L)·I + (L0/L)·d̂·d̂ᵀ]. Shared by the equilibrium
// solve and the implicit integrator.
#pragma once

#include "core/scene.hpp"

#include <Eigen/Core>

namespace tramp {

inline Eigen::Matrix3d link_tangent(const Vec3& d, double stiffness, double rest_length) {
    const double length = d.norm();
    if (length == 0) return stiffness * Eigen::Matrix3d::Identity();
    const Vec3 e = d / length;
    const double ratio = rest_length / length;
    return stiffness * ((1.0 - ratio) * Eigen::Matrix3d::Identity() + ratio * e * e.transpose());
}

}  // namespace tramp
