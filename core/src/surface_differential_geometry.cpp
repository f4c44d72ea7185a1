#include "c3d/core/surface_differential_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "c3d/core/errors.h"

namespace c3d {
namespace {

constexpr double kSingularTolerance = 1e-12;      // sine of the angle between x_u and x_v
constexpr double kRelativeZeroCurvature = 1e-9;   // relative to |k1| + |k2|
constexpr double kScaleZeroCurvature = 1e-12;     // relative to kscale (see the header)
// The kscale term never makes a curvature above this (1/m: a radius of 1000 km)
// "zero": near a pole of the parametrization kscale grows without bound while
// the curvatures themselves stay exact.
constexpr double kFlatCurvature = 1e-6;
constexpr double kTangentTolerance = 1e-7;        // |direction . N| / |direction|

// The shape operator in the orthonormal tangent basis (e1, e2) of the header.
struct ShapeOperator {
  Vec3 point, normal, e1, e2;
  double s11, s12, s22;
  double kscale;
};

ShapeOperator compute_shape_operator(const SurfaceJet& j) {
  const bool finite = is_finite(j.p) && is_finite(j.du) && is_finite(j.dv) && is_finite(j.duu) &&
                      is_finite(j.duv) && is_finite(j.dvv);
  if (!finite) {
    throw Undefined("the surface's derivatives are not finite at this point, so its normal and "
                    "curvatures are not defined");
  }
  const Vec3 m = j.du.cross(j.dv);
  const double a = j.du.norm();
  const double dv_norm = j.dv.norm();
  const double m_norm = m.norm();
  if (!(m_norm > kSingularTolerance * a * dv_norm)) {
    throw Undefined("the surface is singular at this point (x_u and x_v are parallel or zero), so "
                    "its normal is not defined");
  }
  ShapeOperator s;
  s.point = j.p;
  s.normal = m / m_norm;
  s.e1 = j.du / a;
  s.e2 = s.normal.cross(s.e1);
  // Cholesky factor of the first form: x_u = a e1, x_v = b e1 + c e2, c > 0.
  const double b = j.dv.dot(s.e1);
  const double c = m_norm / a;
  // Parameter vectors mapping to e1 and e2: f1 = (1/a, 0), f2 = (-b/(a c), 1/c).
  const double f2u = -b / (a * c);
  const double f2v = 1.0 / c;
  // Second derivatives of the surface along the orthonormal chart.
  const Vec3 x11 = j.duu / (a * a);
  const Vec3 x12 = (j.duu * f2u + j.duv * f2v) / a;
  const Vec3 x22 = j.duu * (f2u * f2u) + j.duv * (2.0 * f2u * f2v) + j.dvv * (f2v * f2v);
  s.s11 = x11.dot(s.normal);
  s.s12 = x12.dot(s.normal);
  s.s22 = x22.dot(s.normal);
  s.kscale = j.duu.norm() / (a * a) + j.duv.norm() / (a * dv_norm) +
             j.dvv.norm() / (dv_norm * dv_norm);
  if (!std::isfinite(s.s11) || !std::isfinite(s.s12) || !std::isfinite(s.s22) ||
      !std::isfinite(s.kscale) || !is_finite(s.normal)) {
    throw Undefined("the surface's curvatures overflow at this point, so they are not defined");
  }
  return s;
}

double zero_tolerance(double k1, double k2, double kscale) {
  return std::max(kRelativeZeroCurvature * (std::abs(k1) + std::abs(k2)),
                  std::min(kScaleZeroCurvature * kscale, kFlatCurvature));
}

PrincipalCurvatures principal_of(const ShapeOperator& s) {
  PrincipalCurvatures pc;
  pc.point = s.point;
  pc.normal = s.normal;
  const double mean = 0.5 * (s.s11 + s.s22);
  const double half_gap = std::hypot(0.5 * (s.s11 - s.s22), s.s12);
  const double det = s.s11 * s.s22 - s.s12 * s.s12;
  // The eigenvalue of larger magnitude has no cancellation; the other one
  // follows from the determinant (accurate when it is near 0, e.g. cylinders).
  if (mean >= 0.0) {
    pc.k1 = mean + half_gap;
    pc.k2 = pc.k1 != 0.0 ? std::min(det / pc.k1, pc.k1) : 0.0;
  } else {
    pc.k2 = mean - half_gap;
    pc.k1 = std::max(det / pc.k2, pc.k2);
  }
  pc.k1 += 0.0;  // no negative zeros in the output
  pc.k2 += 0.0;
  pc.gaussian = det + 0.0;
  pc.mean = mean;

  const double zero = zero_tolerance(pc.k1, pc.k2, s.kscale);
  const bool zero1 = std::abs(pc.k1) <= zero;
  const bool zero2 = std::abs(pc.k2) <= zero;
  bool directions_defined = true;
  if (zero1 && zero2) {
    pc.classification = "planar";
    directions_defined = false;
  } else if (pc.k1 - pc.k2 <= zero) {
    pc.classification = "umbilic";
    directions_defined = false;
  } else if (zero1 || zero2) {
    pc.classification = "parabolic";
  } else {
    pc.classification = det > 0.0 ? "elliptic" : "hyperbolic";
  }
  if (directions_defined) {
    // S = R(theta) diag(k1, k2) R(theta)^T gives tan(2 theta) = 2 s12 / (s11 - s22).
    const double theta = 0.5 * std::atan2(2.0 * s.s12, s.s11 - s.s22);
    pc.dir1 = (std::cos(theta) * s.e1 + std::sin(theta) * s.e2).normalized();
  } else {
    pc.dir1 = s.e1;
  }
  pc.dir2 = s.normal.cross(pc.dir1).normalized();
  return pc;
}

double normal_curvature_of(const ShapeOperator& s, const Vec3& w) {
  const double w_norm = w.norm();
  if (!is_finite(w) || !(w_norm > 0.0)) {
    throw InputRejected("the direction is zero (or not finite), so it gives no tangent direction");
  }
  const double off = w.dot(s.normal) / w_norm;
  if (std::abs(off) > kTangentTolerance) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the direction is not tangent to the surface at this point (it leaves the "
                  "tangent plane at %.3g degrees)",
                  std::asin(std::min(1.0, std::abs(off))) * 180.0 / std::numbers::pi);
    throw InputRejected(buf);
  }
  const double x = w.dot(s.e1);
  const double y = w.dot(s.e2);
  return (s.s11 * x * x + 2.0 * s.s12 * x * y + s.s22 * y * y) / (x * x + y * y);
}

}  // namespace

Vec3 compute_surface_normal(const SurfaceJet& jet) {
  const Vec3 m = jet.du.cross(jet.dv);
  const double m_norm = m.norm();
  if (!is_finite(m) || !(m_norm > kSingularTolerance * jet.du.norm() * jet.dv.norm())) {
    throw Undefined("the surface is singular at this point (x_u and x_v are parallel or zero), so "
                    "its normal is not defined");
  }
  return m / m_norm;
}

PrincipalCurvatures compute_principal_curvatures(const SurfaceJet& jet) {
  return principal_of(compute_shape_operator(jet));
}

double compute_normal_curvature(const SurfaceJet& jet, const Vec3& tangent_direction) {
  return normal_curvature_of(compute_shape_operator(jet), tangent_direction);
}

MeusnierSphere compute_meusnier_sphere(const SurfaceJet& jet, const Vec3& tangent_direction) {
  const ShapeOperator s = compute_shape_operator(jet);
  const double kn = normal_curvature_of(s, tangent_direction);
  const PrincipalCurvatures pc = principal_of(s);
  if (std::abs(kn) <= zero_tolerance(pc.k1, pc.k2, s.kscale)) {
    throw Undefined("the surface does not bend in this direction (normal curvature 0, an "
                    "asymptotic direction), so its Meusnier sphere degenerates to the tangent plane");
  }
  return MeusnierSphere{s.point + s.normal / kn, 1.0 / std::abs(kn)};
}

SurfaceFrame compute_surface_frame(const SurfaceJet& jet) {
  SurfaceFrame f;
  f.origin = jet.p;
  f.normal = compute_surface_normal(jet);
  f.tangent = jet.du.normalized();
  f.binormal = f.normal.cross(f.tangent).normalized();
  return f;
}

}  // namespace c3d
