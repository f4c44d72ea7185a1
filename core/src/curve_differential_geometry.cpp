#include "c3d/core/curve_differential_geometry.h"

#include <cmath>
#include <string>

#include "c3d/core/errors.h"

namespace c3d {
namespace {

// Relative tolerances of the degeneracy tests (see the header).
constexpr double kStraightTolerance = 1e-12;
constexpr double kPlanarTolerance = 1e-12;

// The jet rescaled to unit speed at the point: derivatives with respect to
// sigma = |x'| t, i.e. d1 = x'/|x'|, d2 = x''/|x'|^2, d3 = x'''/|x'|^3. A linear
// change of parameter leaves every invariant unchanged, and after it the
// formulas need no powers of the speed (no overflow for extreme speeds).
struct UnitSpeedJet {
  Vec3 p, d1, d2, d3;
  Vec3 cross;      // d1 x d2 = kappa b
  double kappa;    // |d1 x d2|
  bool straight;   // curvature counts as 0
};

[[noreturn]] void throw_straight(const char* what) {
  throw Undefined(std::string("the curve is straight at this point (curvature 0), so its ") + what +
                  " is not defined");
}

[[noreturn]] void throw_planar(const char* what) {
  throw Undefined(std::string("the curve is planar here (torsion 0): no sphere touches it to third "
                              "order at a single centre, so its ") +
                  what + " is not defined");
}

UnitSpeedJet to_unit_speed(const CurveJet& jet, const char* what) {
  if (!is_finite(jet.p) || !is_finite(jet.d1) || !is_finite(jet.d2) || !is_finite(jet.d3)) {
    throw Undefined(std::string("the curve's derivatives are not finite at this point, so its ") +
                    what + " is not defined");
  }
  const double speed = jet.d1.norm();
  if (!(speed > 0.0)) {
    throw Undefined(std::string("the curve is singular at this point (its derivative x' is zero), "
                                "so its ") +
                    what + " is not defined");
  }
  UnitSpeedJet u;
  u.p = jet.p;
  u.d1 = jet.d1 / speed;
  u.d2 = jet.d2 / speed / speed;
  u.d3 = jet.d3 / speed / speed / speed;
  if (!is_finite(u.d1) || !is_finite(u.d2) || !is_finite(u.d3)) {
    throw Undefined(std::string("the curve's speed is too small at this point to resolve its ") +
                    what);
  }
  u.cross = u.d1.cross(u.d2);
  u.kappa = u.cross.norm();
  // |d1| = 1 up to rounding; keep it in the test so that it reads as in the header.
  u.straight = !(u.kappa > kStraightTolerance * u.d1.norm() * u.d2.norm());
  return u;
}

// Curvature-carrying jet: throws when straight.
UnitSpeedJet curved(const CurveJet& jet, const char* what) {
  UnitSpeedJet u = to_unit_speed(jet, what);
  if (u.straight) throw_straight(what);
  return u;
}

// Torsion of a jet with curvature; exactly 0 at a planar point.
double torsion_of(const UnitSpeedJet& u) {
  const double det = u.cross.dot(u.d3);
  if (!(std::abs(det) > kPlanarTolerance * u.d1.norm() * u.d2.norm() * u.d3.norm())) return 0.0;
  return det / (u.kappa * u.kappa);
}

// d rho / ds for a jet with curvature. With C = d1 x d2 (|C| = kappa) and
// C' = d1 x d3 (d2 x d2 = 0), at unit speed:
//   d kappa/ds = (C . C') / |C| - 3 |C| (d1 . d2)
// (the second term is the change of the speed, d|x'|/dsigma = d1 . d2), and
//   rho' = -kappa_s / kappa^2 = -(C . C') / |C|^3 + 3 (d1 . d2) / |C|.
double radius_derivative_of(const UnitSpeedJet& u) {
  const Vec3 cross_dot = u.d1.cross(u.d3);
  const double k = u.kappa;
  return -u.cross.dot(cross_dot) / (k * k * k) + 3.0 * u.d1.dot(u.d2) / k;
}

// Offset of the Meusnier point along the binormal, rho'/tau; throws at a
// planar point.
double binormal_offset_of(const UnitSpeedJet& u, const char* what) {
  const double tau = torsion_of(u);
  if (tau == 0.0) throw_planar(what);
  return radius_derivative_of(u) / tau;
}

Vec3 binormal_of(const UnitSpeedJet& u) { return u.cross / u.kappa; }

// Unit normal: b x t, orthogonal to both by construction.
Vec3 normal_of(const UnitSpeedJet& u) {
  const Vec3 t = u.d1.normalized();
  return binormal_of(u).cross(t).normalized();
}

}  // namespace

double compute_curvature(const CurveJet& jet) {
  const UnitSpeedJet u = to_unit_speed(jet, "curvature");
  return u.straight ? 0.0 : u.kappa;
}

double compute_torsion(const CurveJet& jet) { return torsion_of(curved(jet, "torsion")); }

CurveFrame compute_frenet_frame(const CurveJet& jet) {
  const UnitSpeedJet u = curved(jet, "normal (and Frenet frame)");
  CurveFrame f;
  f.origin = u.p;
  f.tangent = u.d1.normalized();
  f.binormal = binormal_of(u).normalized();
  f.normal = f.binormal.cross(f.tangent).normalized();
  f.curvature = u.kappa;
  f.torsion = torsion_of(u);
  return f;
}

Vec3 compute_curvature_center(const CurveJet& jet) {
  const UnitSpeedJet u = curved(jet, "centre of curvature");
  return u.p + normal_of(u) / u.kappa;
}

double compute_curvature_radius(const CurveJet& jet) {
  return 1.0 / curved(jet, "radius of curvature").kappa;
}

double compute_radius_derivative(const CurveJet& jet) {
  return radius_derivative_of(curved(jet, "derivative of the radius of curvature"));
}

Vec3 compute_meusnier_point(const CurveJet& jet) {
  const char* what = "Meusnier point (centre of the osculating sphere)";
  const UnitSpeedJet u = curved(jet, what);
  const double beta = binormal_offset_of(u, what);
  return u.p + normal_of(u) / u.kappa + beta * binormal_of(u);
}

double compute_osculating_sphere_radius(const CurveJet& jet) {
  const char* what = "osculating sphere";
  const UnitSpeedJet u = curved(jet, what);
  const double beta = binormal_offset_of(u, what);
  return std::hypot(1.0 / u.kappa, beta);
}

}  // namespace c3d
