#include "c3d/sim/synth/motion.h"

#include <algorithm>
#include <cmath>

namespace c3d::sim::synth {

Vec3 minimum_jerk(const Vec3& a, const Vec3& b, double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  if (tau >= 1.0) return b;  // exactly at the target, whatever the rounding
  const double t3 = tau * tau * tau;
  const double s = t3 * (10.0 - 15.0 * tau + 6.0 * tau * tau);
  return a + (b - a) * s;
}

double reach_duration(double distance) { return 0.25 + 0.55 * std::sqrt(std::max(distance, 0.0)); }

namespace {

/// Rotation whose columns are the device's x, y, z axes in the world.
Eigen::Quaterniond from_axes(const Vec3& x, const Vec3& y, const Vec3& z) {
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  Eigen::Quaterniond q(m);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for one rotation
  return q;
}

Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  return a.cross(n).normalized();
}

}  // namespace

Eigen::Quaterniond look_at(const Vec3& eye, const Vec3& target) {
  Vec3 f = target - eye;
  if (f.norm() < 1e-9) f = Vec3::UnitY();
  const Vec3 z = -f.normalized();
  Vec3 x = Vec3::UnitZ().cross(z);
  x = x.norm() < 1e-6 ? any_perpendicular(z) : x.normalized();
  return from_axes(x, z.cross(x), z);
}

Eigen::Quaterniond pen_orientation(const Vec3& hand, const Vec3& tip) {
  Vec3 d = tip - hand;
  if (d.norm() < 1e-9) d = Vec3::UnitY();
  const Vec3 x = d.normalized();
  Vec3 y = Vec3::UnitZ().cross(x);
  y = y.norm() < 1e-6 ? any_perpendicular(x) : y.normalized();
  return from_axes(x, y, x.cross(y));
}

Eigen::Quaterniond panel_facing(const Vec3& center, const Vec3& eye) {
  Vec3 n = eye - center;
  if (n.norm() < 1e-9) n = -Vec3::UnitY();
  const Vec3 z = n.normalized();
  Vec3 x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
  x = x.norm() < 1e-6 ? any_perpendicular(z) : x.normalized();
  return from_axes(x, z.cross(x), z);
}

}  // namespace c3d::sim::synth
