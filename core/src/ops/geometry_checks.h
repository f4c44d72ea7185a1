#pragma once
// Internal: the degeneracy tests that make objects undefined, with reasons.
#include <string>

#include "c3d/core/errors.h"
#include "c3d/core/value.h"

namespace c3d::ops {

/// Relative tolerance for "equal points" and "parallel directions".
inline constexpr double kCoincidence = 1e-12;

inline double scale_of(const Vec3& a, const Vec3& b) {
  return std::max({1.0, a.norm(), b.norm()});
}

/// Unit vector from a to b; Undefined if they coincide.
inline Vec3 unit_between(const Vec3& a, const Vec3& b, const std::string& what) {
  const Vec3 d = b - a;
  if (!(d.norm() > kCoincidence * scale_of(a, b))) throw Undefined(what);
  return d / d.norm();
}

inline Vec3 unit(const Vec3& v, const std::string& what) {
  const double n = v.norm();
  if (!(n > 1e-300) || !std::isfinite(n)) throw Undefined(what);
  return v / n;
}

inline const Vec3& point_of(const Value& v) { return std::get<PointValue>(v).point; }

/// Some unit vector perpendicular to n (deterministic).
inline Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (a - a.dot(n) * n).normalized();
}

}  // namespace c3d::ops
