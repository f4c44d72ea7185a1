// Differential geometry of curves from exact jets: closed forms (helices of
// both hands, an ellipse, the cubic Bezier of the reference suite), the
// invariance under reparametrization and scaling, and the degenerate points.
#include "c3d/core/curve_differential_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "c3d/core/errors.h"
#include "vector_assertions.h"

namespace c3d {
namespace {

using test::near;

::testing::AssertionResult near_relative(double a, double b, double tol) {
  const double d = std::abs(a - b);
  if (d <= tol * std::abs(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative error "
                                       << d / std::abs(b) << " > " << tol;
}

// Expects fn(jet) to throw Undefined with a message containing `word`.
template <class F>
::testing::AssertionResult undefined_because(F fn, const std::string& word) {
  try {
    fn();
  } catch (const Undefined& e) {
    if (std::string(e.what()).find(word) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message without '" << word << "': " << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "wrong exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "no exception";
}

// x(t) = (r cos t, s r sin t, c t); s = +1 with c > 0 is right-handed, s = -1
// mirrors it into a left-handed helix.
CurveJet helix_jet(double r, double c, double t, double s = 1.0) {
  const double ct = std::cos(t), st = std::sin(t);
  return CurveJet{Vec3(r * ct, s * r * st, c * t), Vec3(-r * st, s * r * ct, c),
                  Vec3(-r * ct, -s * r * st, 0.0), Vec3(r * st, -s * r * ct, 0.0)};
}

// x(t) = (a cos t, b sin t, 0)
CurveJet ellipse_jet(double a, double b, double t) {
  const double ct = std::cos(t), st = std::sin(t);
  return CurveJet{Vec3(a * ct, b * st, 0.0), Vec3(-a * st, b * ct, 0.0), Vec3(-a * ct, -b * st, 0.0),
                  Vec3(a * st, -b * ct, 0.0)};
}

// The cubic Bezier of reference/eval/bezier_cubic.jsonl.
CurveJet bezier_jet(double t) {
  const Vec3 c0(0, 0, 0), c1(1, 1, 0), c2(2, 0, 1), c3(3, 2, 1);
  const double s = 1.0 - t;
  return CurveJet{s * s * s * c0 + 3 * t * s * s * c1 + 3 * t * t * s * c2 + t * t * t * c3,
                  3 * (s * s * (c1 - c0) + 2 * t * s * (c2 - c1) + t * t * (c3 - c2)),
                  6 * (s * (c2 - 2 * c1 + c0) + t * (c3 - 2 * c2 + c1)),
                  6 * (c3 - 3 * c2 + 3 * c1 - c0)};
}

// The jet of x(sigma(t)) from the jet of x at sigma(t) and sigma', sigma'',
// sigma''' (chain rule, Faa di Bruno).
CurveJet reparametrize(const CurveJet& j, double s1, double s2, double s3) {
  return CurveJet{j.p, j.d1 * s1, j.d2 * (s1 * s1) + j.d1 * s2,
                  j.d3 * (s1 * s1 * s1) + j.d2 * (3 * s1 * s2) + j.d1 * s3};
}

CurveJet scale(const CurveJet& j, double k) { return CurveJet{k * j.p, k * j.d1, k * j.d2, k * j.d3}; }

// A rotation taking the xy-plane to a tilted plane (no exactly zero entries).
Eigen::Matrix3d tilt() {
  return (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(-1.1, Vec3(-2, 1, 0.5).normalized()))
      .toRotationMatrix();
}

CurveJet rotate(const CurveJet& j, const Eigen::Matrix3d& r) {
  return CurveJet{r * j.p, r * j.d1, r * j.d2, r * j.d3};
}

void expect_orthonormal_right_handed(const CurveFrame& f) {
  EXPECT_NEAR(f.tangent.norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.normal.norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.binormal.norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.tangent.dot(f.normal), 0.0, 1e-15);
  EXPECT_NEAR(f.tangent.dot(f.binormal), 0.0, 1e-15);
  EXPECT_NEAR(f.normal.dot(f.binormal), 0.0, 1e-15);
  EXPECT_TRUE(near(f.tangent.cross(f.normal), f.binormal, 1e-15));
}

TEST(CurveDifferentialGeometry, RightHandedHelixMatchesClosedForm) {
  const double r = 2.0, c = 0.5;
  for (double t : {-2.0, 0.0, std::numbers::pi / 3, 1.3, 7.0}) {
    const CurveJet j = helix_jet(r, c, t);
    const double kappa = r / (r * r + c * c), tau = c / (r * r + c * c);
    EXPECT_TRUE(near_relative(compute_curvature(j), kappa, 1e-15));
    EXPECT_TRUE(near_relative(compute_torsion(j), tau, 1e-15));
    EXPECT_TRUE(near_relative(compute_curvature_radius(j), 1.0 / kappa, 1e-15));
    EXPECT_NEAR(compute_radius_derivative(j), 0.0, 1e-15);
    // The centre of curvature lies on the axis' side at distance 1/kappa.
    const Vec3 centre(-c * c / r * std::cos(t), -c * c / r * std::sin(t), c * t);
    EXPECT_TRUE(near(compute_curvature_center(j), centre, 1e-14));
    // rho' = 0: the Meusnier point is the centre of curvature.
    EXPECT_TRUE(near(compute_meusnier_point(j), centre, 1e-14));
    EXPECT_TRUE(near_relative(compute_osculating_sphere_radius(j), 1.0 / kappa, 1e-15));
    const CurveFrame f = compute_frenet_frame(j);
    expect_orthonormal_right_handed(f);
    EXPECT_TRUE(near(f.normal, Vec3(-std::cos(t), -std::sin(t), 0.0), 1e-15));
    EXPECT_GT(f.binormal.z(), 0.0);
  }
}

TEST(CurveDifferentialGeometry, LeftHandedHelixHasNegativeTorsion) {
  const double r = 1.5, c = 0.8;
  for (double t : {-1.0, 0.4, 3.0}) {
    const CurveJet right = helix_jet(r, c, t);
    const CurveJet left = helix_jet(r, c, t, -1.0);
    EXPECT_TRUE(near_relative(compute_torsion(left), -c / (r * r + c * c), 1e-15));
    EXPECT_TRUE(near_relative(compute_curvature(left), compute_curvature(right), 1e-15));
    // c < 0 is the other way to make a left-handed helix.
    EXPECT_TRUE(near_relative(compute_torsion(helix_jet(r, -c, t)), -c / (r * r + c * c), 1e-15));
    const Vec3 centre(-c * c / r * std::cos(t), c * c / r * std::sin(t), c * t);
    EXPECT_TRUE(near(compute_meusnier_point(left), centre, 1e-14));
    expect_orthonormal_right_handed(compute_frenet_frame(left));
  }
}

TEST(CurveDifferentialGeometry, HelixMatchesReferenceSuite) {
  // reference/eval/helix_right: radius 2, parameter 0.5, at sigma = pi/3.
  const CurveFrame f = compute_frenet_frame(helix_jet(2.0, 0.5, std::numbers::pi / 3));
  EXPECT_TRUE(near(f.origin, Vec3(0.9999999999999961, 1.7320508075688796, 0.5235987755983), 1e-9));
  EXPECT_TRUE(near(f.tangent, Vec3(-0.840168050416807, 0.48507125007266405, 0.24253562503633297), 1e-9));
  EXPECT_TRUE(near(f.normal, Vec3(-0.49999999999999806, -0.8660254037844398, 0.0), 1e-9));
  EXPECT_TRUE(near(f.binormal, Vec3(0.21004201260420174, -0.12126781251816601, 0.9701425001453319), 1e-9));
  EXPECT_TRUE(near_relative(f.curvature, 0.47058823529411764, 1e-9));
  EXPECT_TRUE(near_relative(f.torsion, 0.11764705882352941, 1e-9));
  const Vec3 m(-0.06249999999999976, -0.10825317547305498, 0.5235987755983);
  EXPECT_TRUE(near(compute_meusnier_point(helix_jet(2.0, 0.5, std::numbers::pi / 3)), m, 1e-9));
}

TEST(CurveDifferentialGeometry, BezierCubicMatchesReferenceSuite) {
  // reference/eval/bezier_cubic.expect.json; the point [0.9, 0.495, 0.216] is t = 0.3.
  const CurveJet j = bezier_jet(0.3);
  const CurveFrame f = compute_frenet_frame(j);
  EXPECT_TRUE(near(f.origin, Vec3(0.9, 0.495, 0.216), 1e-15));
  EXPECT_TRUE(near(f.tangent, Vec3(0.8984250935501742, 0.22460627338754355, 0.3773385392910732), 1e-9));
  EXPECT_TRUE(near(f.normal, Vec3(-0.05430404249034547, -0.7958699436608306, 0.6030274485846503), 1e-9));
  EXPECT_TRUE(near(f.binormal, Vec3(0.43575614998364337, -0.5622659999788946, -0.7028324999736183), 1e-9));
  EXPECT_TRUE(near_relative(f.curvature, 0.3439319564475343, 1e-9));
  EXPECT_TRUE(near_relative(f.torsion, -0.6586313640255549, 1e-9));
  EXPECT_TRUE(near_relative(compute_curvature(j), 0.3439319564475343, 1e-9));
  EXPECT_TRUE(near_relative(compute_torsion(j), -0.6586313640255549, 1e-9));
  EXPECT_TRUE(near(compute_curvature_center(j),
                   Vec3(0.7421081802015412, -1.8190331357439242, 1.9693335803200949), 1e-9));
  EXPECT_TRUE(near_relative(compute_curvature_radius(j), 2.9075518609232422, 1e-9));
  EXPECT_TRUE(near(compute_meusnier_point(j), Vec3(-4.05168, 4.3665, 9.70125), 1e-8));
  EXPECT_TRUE(near_relative(compute_osculating_sphere_radius(j), 11.378823077757207, 1e-8));
  expect_orthonormal_right_handed(f);
}

TEST(CurveDifferentialGeometry, OsculatingSphereTouchesToThirdOrder) {
  // f(t) = |x(t) - M|^2 - R^2 and its first three derivatives vanish at the
  // point: an independent check of the Meusnier point and the sphere radius.
  for (double t : {0.1, 0.3, 0.55, 0.9}) {
    const CurveJet j = bezier_jet(t);
    const Vec3 m = compute_meusnier_point(j);
    const double radius = compute_osculating_sphere_radius(j);
    const Vec3 r = j.p - m;
    const double size = radius * radius;
    EXPECT_NEAR(r.squaredNorm() - radius * radius, 0.0, 1e-14 * size);
    EXPECT_NEAR(2 * r.dot(j.d1), 0.0, 1e-14 * size);
    EXPECT_NEAR(2 * (j.d1.squaredNorm() + r.dot(j.d2)), 0.0, 1e-13 * size);
    EXPECT_NEAR(2 * (3 * j.d1.dot(j.d2) + r.dot(j.d3)), 0.0, 1e-13 * size);
    // And the osculating circle: centre in the osculating plane, second order.
    const Vec3 cc = compute_curvature_center(j);
    const Vec3 rc = j.p - cc;
    EXPECT_NEAR(rc.dot(j.d1), 0.0, 1e-14);
    EXPECT_NEAR(j.d1.squaredNorm() + rc.dot(j.d2), 0.0, 1e-13);
    EXPECT_NEAR(rc.dot(j.d1.cross(j.d2)), 0.0, 1e-13);
  }
}

TEST(CurveDifferentialGeometry, EllipseIsPlanarWithClosedFormCurvature) {
  const double a = 3.0, b = 2.0;
  for (double t : {0.0, 0.7, 2.0, 4.5}) {
    const CurveJet j = ellipse_jet(a, b, t);
    const double st = std::sin(t), ct = std::cos(t);
    const double w = a * a * st * st + b * b * ct * ct;
    const double kappa = a * b / std::pow(w, 1.5);
    EXPECT_TRUE(near_relative(compute_curvature(j), kappa, 1e-15));
    EXPECT_EQ(compute_torsion(j), 0.0);
    // rho = w^(3/2)/(ab), ds/dt = sqrt(w): rho' = 3 (a^2 - b^2) sin t cos t / (ab).
    EXPECT_NEAR(compute_radius_derivative(j), 3 * (a * a - b * b) * st * ct / (a * b), 1e-14);
    EXPECT_TRUE(undefined_because([&] { compute_meusnier_point(j); }, "planar"));
    EXPECT_TRUE(undefined_because([&] { compute_osculating_sphere_radius(j); }, "planar"));
    const CurveFrame f = compute_frenet_frame(j);
    EXPECT_EQ(f.torsion, 0.0);
    EXPECT_TRUE(near(f.binormal, Vec3::UnitZ(), 1e-15));
  }
}

TEST(CurveDifferentialGeometry, EllipseMatchesReferenceSuite) {
  // reference/eval/ellipse_flat: semi-axes 3 and 2, at t = 0.7.
  const Vec3 origin(2.2945265618534654, 1.288435374475382, 0.0);
  const double t = std::atan2(origin.y() / 2.0, origin.x() / 3.0);
  const CurveJet j = ellipse_jet(3.0, 2.0, t);
  const CurveFrame f = compute_frenet_frame(j);
  EXPECT_TRUE(near(f.origin, origin, 1e-9));
  EXPECT_TRUE(near(f.tangent, Vec3(-0.7841114971793068, 0.6206199803351692, 0.0), 1e-9));
  EXPECT_TRUE(near(f.normal, Vec3(-0.6206199803351692, -0.7841114971793068, 0.0), 1e-9));
  EXPECT_TRUE(near(f.binormal, Vec3(0.0, 0.0, 1.0), 1e-9));
  EXPECT_TRUE(near_relative(f.curvature, 0.40070339182162906, 1e-9));
  EXPECT_TRUE(near(compute_curvature_center(j), Vec3(0.7457001905223366, -0.6684023094151246, 0.0), 1e-9));
  EXPECT_TRUE(near_relative(compute_curvature_radius(j), 2.495611518170389, 1e-9));
}

TEST(CurveDifferentialGeometry, TiltedPlanarCurveHasExactlyZeroTorsion) {
  // In a tilted plane the triple product is rounding noise, not exactly 0.
  const Eigen::Matrix3d r = tilt();
  for (double t : {0.3, 1.7, 5.0}) {
    const CurveJet j = rotate(ellipse_jet(3.0, 2.0, t), r);
    EXPECT_EQ(compute_torsion(j), 0.0);
    EXPECT_TRUE(undefined_because([&] { compute_meusnier_point(j); }, "planar"));
    EXPECT_TRUE(near_relative(compute_curvature(j), compute_curvature(ellipse_jet(3.0, 2.0, t)), 1e-14));
  }
}

TEST(CurveDifferentialGeometry, InvariantUnderReparametrization) {
  // t -> sigma(t) = 2 t + t^3: sigma' = 2 + 3t^2, sigma'' = 6t, sigma''' = 6.
  for (double t : {-0.4, 0.0, 0.3, 0.8}) {
    const double sigma = 2 * t + t * t * t;
    const double s1 = 2 + 3 * t * t, s2 = 6 * t, s3 = 6.0;
    for (const CurveJet& j : {bezier_jet(sigma * 0.25 + 0.3), helix_jet(1.2, -0.7, sigma)}) {
      const CurveJet k = reparametrize(j, s1, s2, s3);
      EXPECT_TRUE(near_relative(compute_curvature(k), compute_curvature(j), 1e-14));
      EXPECT_TRUE(near_relative(compute_torsion(k), compute_torsion(j), 1e-13));
      EXPECT_NEAR(compute_radius_derivative(k), compute_radius_derivative(j), 1e-13);
      EXPECT_TRUE(near(compute_curvature_center(k), compute_curvature_center(j), 1e-13));
      EXPECT_TRUE(near(compute_meusnier_point(k), compute_meusnier_point(j), 1e-12));
      const CurveFrame fj = compute_frenet_frame(j), fk = compute_frenet_frame(k);
      EXPECT_TRUE(near(fk.tangent, fj.tangent, 1e-15));
      EXPECT_TRUE(near(fk.normal, fj.normal, 1e-14));
      EXPECT_TRUE(near(fk.binormal, fj.binormal, 1e-14));
    }
  }
}

TEST(CurveDifferentialGeometry, ReversedParameterFlipsTangentAndBinormalOnly) {
  const CurveJet j = bezier_jet(0.3);
  const CurveJet k = reparametrize(j, -1.0, 0.0, 0.0);  // t -> -t
  const CurveFrame fj = compute_frenet_frame(j), fk = compute_frenet_frame(k);
  EXPECT_TRUE(near(fk.tangent, -fj.tangent, 1e-15));
  EXPECT_TRUE(near(fk.normal, fj.normal, 1e-15));
  EXPECT_TRUE(near(fk.binormal, -fj.binormal, 1e-15));
  EXPECT_TRUE(near_relative(fk.torsion, fj.torsion, 1e-15));
  EXPECT_TRUE(near(compute_meusnier_point(k), compute_meusnier_point(j), 1e-13));
}

TEST(CurveDifferentialGeometry, ScalesWithTheModel) {
  for (double k : {1e-6, 1e6}) {
    const CurveJet j = bezier_jet(0.3), s = scale(j, k);
    EXPECT_TRUE(near_relative(compute_curvature(s), compute_curvature(j) / k, 1e-14));
    EXPECT_TRUE(near_relative(compute_torsion(s), compute_torsion(j) / k, 1e-14));
    EXPECT_NEAR(compute_radius_derivative(s), compute_radius_derivative(j), 1e-13);
    EXPECT_TRUE(near(compute_meusnier_point(s) / k, compute_meusnier_point(j), 1e-13));
    // Planarity and straightness are relative tests too.
    EXPECT_EQ(compute_torsion(scale(rotate(ellipse_jet(3, 2, 0.4), tilt()), k)), 0.0);
  }
  // A huge circle (radius 1e8) is curved, not straight.
  const double big = 1e8;
  const CurveJet circle{Vec3(big, 0, 0), Vec3(0, 1, 0), Vec3(-1 / big, 0, 0), Vec3(0, -1 / (big * big), 0)};
  EXPECT_TRUE(near_relative(compute_curvature(circle), 1 / big, 1e-15));
}

TEST(CurveDifferentialGeometry, StraightLineHasZeroCurvatureAndNoFrame) {
  const Vec3 p(1, 2, 3), v(0.3, -1.2, 2.0);
  // x = p + t v, and x = p + (t + t^2 + t^3) v at t = 0.5 (straight, uneven speed).
  const CurveJet uniform{p, v, Vec3::Zero(), Vec3::Zero()};
  const CurveJet uneven{p + 0.875 * v, 2.75 * v, 5.0 * v, 6.0 * v};
  for (const CurveJet& j : {uniform, uneven}) {
    EXPECT_EQ(compute_curvature(j), 0.0);
    EXPECT_TRUE(undefined_because([&] { compute_torsion(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_frenet_frame(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_curvature_center(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_curvature_radius(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_radius_derivative(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_meusnier_point(j); }, "straight"));
    EXPECT_TRUE(undefined_because([&] { compute_osculating_sphere_radius(j); }, "straight"));
  }
}

TEST(CurveDifferentialGeometry, InflectionPointIsStraight) {
  // x = (t, t^3, 0) at t = 0: x'' = 0.
  const CurveJet j{Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero(), Vec3(0, 6, 0)};
  EXPECT_EQ(compute_curvature(j), 0.0);
  EXPECT_TRUE(undefined_because([&] { compute_frenet_frame(j); }, "curvature 0"));
}

TEST(CurveDifferentialGeometry, SingularPointIsUndefined) {
  // The cusp x = (t^2, t^3, 0) at t = 0.
  const CurveJet cusp{Vec3::Zero(), Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 6, 0)};
  EXPECT_TRUE(undefined_because([&] { compute_curvature(cusp); }, "singular"));
  EXPECT_TRUE(undefined_because([&] { compute_frenet_frame(cusp); }, "singular"));
  EXPECT_TRUE(undefined_because([&] { compute_meusnier_point(cusp); }, "singular"));
}

TEST(CurveDifferentialGeometry, NonFiniteJetIsUndefinedNotNaN) {
  CurveJet j = bezier_jet(0.3);
  j.d3.x() = std::nan("");
  EXPECT_TRUE(undefined_because([&] { compute_torsion(j); }, "not finite"));
}

}  // namespace
}  // namespace c3d
