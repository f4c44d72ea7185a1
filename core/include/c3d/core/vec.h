#pragma once
// Vector types of the kernel's public interface. Coordinates are metres in the
// world frame of construction.md (right-handed, z up).
#include <Eigen/Dense>

namespace c3d {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

/// True when every coordinate is finite (no NaN, no infinity).
inline bool is_finite(const Vec3& v) { return v.allFinite(); }

}  // namespace c3d
