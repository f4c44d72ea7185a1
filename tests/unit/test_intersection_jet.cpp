// Exact intersection curves of two parametric surfaces: Newton refinement of a
// point and the jet by implicit differentiation, checked on two crossing
// cylinders against the reference suite and against an independent
// closed-form parametrization of their intersection.
#include "c3d/core/intersection_jet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "c3d/core/curve_differential_geometry.h"
#include "c3d/core/errors.h"
#include "vector_assertions.h"

namespace c3d {
namespace {

constexpr double kPi = std::numbers::pi;

using test::near;

::testing::AssertionResult near_up_to_sign(const Vec3& a, const Vec3& b, double tol) {
  return (a - b).norm() <= (a + b).norm() ? near(a, b, tol) : near(a, -b, tol);
}

::testing::AssertionResult near_relative(double a, double b, double tol) {
  const double d = std::abs(a - b);
  if (d <= tol * std::abs(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative error "
                                       << d / std::abs(b) << " > " << tol;
}

/// A surface given by a closed-form jet (to_occt is not needed here).
class ClosedFormSurface : public SurfaceGeometry {
 public:
  using JetFunction = std::function<SurfaceJet(double, double)>;
  ClosedFormSurface(JetFunction f, ParameterBounds b, bool u_periodic)
      : f_(std::move(f)), b_(b), u_periodic_(u_periodic) {}
  ParameterBounds bounds() const override { return b_; }
  bool is_u_periodic() const override { return u_periodic_; }
  SurfaceJet jet(double u, double v) const override { return f_(u, v); }
  opencascade::handle<Geom_Surface> to_occt() const override { return {}; }

 private:
  JetFunction f_;
  ParameterBounds b_;
  bool u_periodic_;
};

// y^2 + z^2 = 1 (axis x): S1(u, v) = (v, cos u, sin u).
ClosedFormSurface cylinder_x(double x0 = -3, double x1 = 3) {
  return ClosedFormSurface(
      [](double u, double v) {
        const double cu = std::cos(u), su = std::sin(u);
        SurfaceJet j;
        j.p = Vec3(v, cu, su);
        j.du = Vec3(0, -su, cu);
        j.dv = Vec3(1, 0, 0);
        j.duu = Vec3(0, -cu, -su);
        j.duuu = Vec3(0, su, -cu);
        j.duv = j.dvv = j.duuv = j.duvv = j.dvvv = Vec3::Zero();
        return j;
      },
      ParameterBounds{0, 2 * kPi, x0, x1}, true);
}

// x^2 + y^2 = 0.25 (axis z): S2(u, v) = (0.5 cos u, 0.5 sin u, v).
ClosedFormSurface cylinder_z() {
  return ClosedFormSurface(
      [](double u, double v) {
        const double cu = std::cos(u), su = std::sin(u);
        SurfaceJet j;
        j.p = Vec3(0.5 * cu, 0.5 * su, v);
        j.du = Vec3(-0.5 * su, 0.5 * cu, 0);
        j.dv = Vec3(0, 0, 1);
        j.duu = Vec3(-0.5 * cu, -0.5 * su, 0);
        j.duuu = Vec3(0.5 * su, -0.5 * cu, 0);
        j.duv = j.dvv = j.duuv = j.duvv = j.dvvv = Vec3::Zero();
        return j;
      },
      ParameterBounds{0, 2 * kPi, -3, 3}, true);
}

// The plane z = 1, tangent to cylinder_x along the line y = 0, z = 1.
ClosedFormSurface plane_z1() {
  return ClosedFormSurface(
      [](double u, double v) {
        SurfaceJet j;
        j.p = Vec3(u, v, 1);
        j.du = Vec3(1, 0, 0);
        j.dv = Vec3(0, 1, 0);
        j.duu = j.duv = j.dvv = j.duuu = j.duuv = j.duvv = j.dvvv = Vec3::Zero();
        return j;
      },
      ParameterBounds{-3, 3, -3, 3}, false);
}

// The upper branch of the intersection, x(phi) = (cos phi / 2, sin phi / 2,
// sqrt(1 - sin^2 phi / 4)), and its derivatives in closed form.
CurveJet closed_form_jet(double phi) {
  const double s = std::sin(phi), c = std::cos(phi);
  // w = z^2 = 1 - s^2/4 and its derivatives; then 2 z z' = w', ...
  const double w = 1 - 0.25 * s * s, w1 = -0.5 * s * c, w2 = -0.5 * std::cos(2 * phi),
               w3 = std::sin(2 * phi);
  const double z = std::sqrt(w), z1 = w1 / (2 * z), z2 = (0.5 * w2 - z1 * z1) / z,
               z3 = (0.5 * w3 - 3 * z1 * z2) / z;
  return CurveJet{Vec3(0.5 * c, 0.5 * s, z), Vec3(-0.5 * s, 0.5 * c, z1),
                  Vec3(-0.5 * c, -0.5 * s, z2), Vec3(0.5 * s, -0.5 * c, z3)};
}

// Exact parameters of the closed-form point on both cylinders.
IntersectionParameters parameters_of(const Vec3& x) {
  return IntersectionParameters{Vec2(std::atan2(x.z(), x.y()), x.x()),
                                Vec2(std::atan2(x.y(), x.x()), x.z())};
}

// The reference point of two_cylinders.*.jsonl.
const Vec3 kNear(0.46053049700144255, 0.19470917115432523, 0.9808610190380672);

IntersectionParameters perturbed_guess() {
  IntersectionParameters g = parameters_of(kNear);
  g.uv1 += Vec2(0.05, -0.03);
  g.uv2 += Vec2(-0.04, 0.02);
  return g;
}

TEST(IntersectionJet, RefineNearestConvergesToTheReferencePoint) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const std::optional<IntersectionParameters> at =
      refine_intersection_nearest(s1, s2, kNear, perturbed_guess());
  ASSERT_TRUE(at.has_value());
  const Vec3 p1 = s1.point(at->uv1[0], at->uv1[1]);
  const Vec3 p2 = s2.point(at->uv2[0], at->uv2[1]);
  EXPECT_LE((p1 - p2).norm(), 1e-15);
  EXPECT_TRUE(near(p1, kNear, 1e-15));  // the reference point is on the curve
}

TEST(IntersectionJet, MatchesTwoCylindersReferenceSuite) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const auto at = refine_intersection_nearest(s1, s2, kNear, perturbed_guess());
  ASSERT_TRUE(at.has_value());
  for (const Vec3& hint : {Vec3(0, 0, 0), Vec3(1, -2, 0.5), Vec3(-1, 2, -0.5)}) {
    const CurveJet j = compute_intersection_jet(s1, s2, *at, hint);
    EXPECT_NEAR(j.d1.norm(), 1.0, 1e-15);  // straight seed: unit speed at the point
    if (!hint.isZero()) {
      EXPECT_GT(j.d1.dot(hint), 0.0);
    }
    const CurveFrame f = compute_frenet_frame(j);
    EXPECT_TRUE(near(f.origin, kNear, 1e-15));
    EXPECT_TRUE(near_relative(f.curvature, 2.060934682523226, 1e-9));
    EXPECT_TRUE(near_relative(f.torsion, 0.7584700654388947, 1e-9));
    EXPECT_TRUE(near_up_to_sign(f.tangent, Vec3(-0.3830680221190351, 0.9060410743159799, -0.1798567821411121), 1e-9));
    EXPECT_TRUE(near(f.normal, Vec3(-0.8408345753138864, -0.4226342065550405, -0.3381974931993254), 1e-9));
    EXPECT_TRUE(near_up_to_sign(f.binormal, Vec3(-0.38243444848303976, 0.021677156223462734, 0.9237283115243013), 1e-9));
    EXPECT_TRUE(near(compute_curvature_center(j),
                     Vec3(0.05254348875504678, -0.010360019120838953, 0.8167619352256359), 1e-9));
    EXPECT_TRUE(near_relative(compute_curvature_radius(j), 0.48521673611494015, 1e-9));
    EXPECT_TRUE(near(compute_meusnier_point(j),
                     Vec3(-0.11048179037359454, -0.0011194173443441785, 1.2105315509666097), 1e-9));
    EXPECT_TRUE(near_relative(compute_osculating_sphere_radius(j), 0.6458733789551887, 1e-9));
  }
}

TEST(IntersectionJet, StraightSeedJetMatchesClosedFormByChainRule) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  for (double phi : {0.0, 0.4, 1.2, 2.5, -2.0}) {
    const CurveJet x = closed_form_jet(phi);
    const CurveJet j = compute_intersection_jet(s1, s2, parameters_of(x.p), x.d1);
    // t = (x(phi) - x0) . T with T = x_phi/|x_phi|; invert t = g(phi).
    const Vec3 t = x.d1.normalized();
    const double g1 = x.d1.dot(t), g2 = x.d2.dot(t), g3 = x.d3.dot(t);
    const double p1 = 1 / g1, p2 = -g2 / (g1 * g1 * g1), p3 = (3 * g2 * g2 - g1 * g3) / std::pow(g1, 5);
    EXPECT_TRUE(near(j.p, x.p, 1e-15));
    EXPECT_TRUE(near(j.d1, x.d1 * p1, 1e-15));
    EXPECT_TRUE(near(j.d2, x.d2 * (p1 * p1) + x.d1 * p2, 1e-14));
    EXPECT_TRUE(near(j.d3, x.d3 * (p1 * p1 * p1) + x.d2 * (3 * p1 * p2) + x.d1 * p3, 1e-13));
  }
}

TEST(IntersectionJet, CircularSeedReproducesClosedFormDerivatives) {
  // The normal plane of the circle c(t) = (R cos t, R sin t, h) at t is the
  // plane through the z-axis at angle t, which meets the curve at phi = t: the
  // jet with respect to t is the closed form's. The seed's point is far from
  // the curve and c'', c''', c'''' are all nonzero.
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const double r = 2.0, h = 0.3;
  for (double t : {0.4, 1.0, 2.8, -1.3}) {
    const double c = std::cos(t), s = std::sin(t);
    const SeedJet seed{Vec3(r * c, r * s, h), Vec3(-r * s, r * c, 0), Vec3(-r * c, -r * s, 0),
                       Vec3(r * s, -r * c, 0), Vec3(r * c, r * s, 0)};
    const CurveJet x = closed_form_jet(t);
    IntersectionParameters guess = parameters_of(x.p);
    guess.uv1 += Vec2(0.02, 0.01);
    guess.uv2 += Vec2(-0.01, 0.03);
    const auto at = refine_intersection_in_plane(s1, s2, seed.p, seed.d1, guess);
    ASSERT_TRUE(at.has_value());
    const CurveJet j = compute_intersection_jet(s1, s2, *at, seed);
    EXPECT_TRUE(near(j.p, x.p, 1e-15));
    EXPECT_TRUE(near(j.d1, x.d1, 1e-15));
    EXPECT_TRUE(near(j.d2, x.d2, 1e-14));
    EXPECT_TRUE(near(j.d3, x.d3, 1e-14));
  }
}

TEST(IntersectionJet, GeneralSeedJetSatisfiesTheDefiningEquationsToThirdOrder) {
  // For a polynomial seed c(t) = c0 + t e1 + t^2 e2 + t^3 e3 + t^4 e4 at t = 0,
  // check the implicit equations of both cylinders, F(x(t)) = 0, and
  // h(t) = (x - c) . c' = 0, differentiated three times.
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const CurveJet x = closed_form_jet(0.4);
  const SeedJet seed{x.p + Vec3(0.05, -0.1, 0.08), x.d1.normalized() + Vec3(0.1, 0.2, -0.1),
                     2 * Vec3(0.3, -0.2, 0.5), 6 * Vec3(-0.4, 0.1, 0.2), 24 * Vec3(0.2, 0.3, -0.1)};
  const auto at = refine_intersection_in_plane(s1, s2, seed.p, seed.d1, parameters_of(x.p));
  ASSERT_TRUE(at.has_value());
  const CurveJet j = compute_intersection_jet(s1, s2, *at, seed);
  // F1 = y^2 + z^2 - 1, F2 = x^2 + y^2 - 1/4: quadratic, so with the diagonal
  // Hessian H: F' = grad . x', F'' = grad . x'' + x'.H x', F''' = grad . x''' + 3 x'.H x''.
  const Eigen::DiagonalMatrix<double, 3> h1(0, 2, 2), h2(2, 2, 0);
  for (const auto* hess : {&h1, &h2}) {
    const Vec3 grad = *hess * j.p;
    const double f0 = 0.5 * j.p.dot(*hess * j.p) - (hess == &h1 ? 1.0 : 0.25);
    EXPECT_NEAR(f0, 0.0, 1e-15);
    EXPECT_NEAR(grad.dot(j.d1), 0.0, 1e-15);
    EXPECT_NEAR(grad.dot(j.d2) + j.d1.dot(*hess * j.d1), 0.0, 1e-14);
    EXPECT_NEAR(grad.dot(j.d3) + 3 * j.d1.dot(*hess * j.d2), 0.0, 1e-13);
  }
  const Vec3 r = j.p - seed.p;
  EXPECT_NEAR(r.dot(seed.d1), 0.0, 1e-15);
  EXPECT_NEAR((j.d1 - seed.d1).dot(seed.d1) + r.dot(seed.d2), 0.0, 1e-15);
  EXPECT_NEAR((j.d2 - seed.d2).dot(seed.d1) + 2 * (j.d1 - seed.d1).dot(seed.d2) + r.dot(seed.d3), 0.0,
              1e-14);
  EXPECT_NEAR((j.d3 - seed.d3).dot(seed.d1) + 3 * (j.d2 - seed.d2).dot(seed.d2) +
                  3 * (j.d1 - seed.d1).dot(seed.d3) + r.dot(seed.d4),
              0.0, 1e-13);
  // Whatever the seed, the geometry is the curve's own.
  const CurveJet straight = compute_intersection_jet(s1, s2, *at, Vec3::Zero());
  EXPECT_TRUE(near_relative(compute_curvature(j), compute_curvature(straight), 1e-13));
  EXPECT_TRUE(near_relative(compute_torsion(j), compute_torsion(straight), 1e-12));
  EXPECT_TRUE(near(compute_meusnier_point(j), compute_meusnier_point(straight), 1e-12));
}

TEST(IntersectionJet, RefineNearestFindsTheFootOfAnOffCurvePoint) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const Vec3 q = kNear + Vec3(0.03, -0.05, 0.04);
  const auto at = refine_intersection_nearest(s1, s2, q, perturbed_guess());
  ASSERT_TRUE(at.has_value());
  const Vec3 p = s1.point(at->uv1[0], at->uv1[1]);
  EXPECT_LE((p - s2.point(at->uv2[0], at->uv2[1])).norm(), 1e-15);
  const CurveJet j = compute_intersection_jet(s1, s2, *at, Vec3::Zero());
  EXPECT_NEAR((p - q).dot(j.d1), 0.0, 1e-15);
  // A local minimum of the distance along the closed-form curve.
  const double phi = std::atan2(p.y(), p.x());
  for (double d : {-1e-3, 1e-3}) {
    EXPECT_GT((closed_form_jet(phi + d).p - q).norm(), (p - q).norm());
  }
}

TEST(IntersectionJet, RefineWrapsPeriodicParameters) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  IntersectionParameters g = perturbed_guess();
  g.uv1[0] += 4 * kPi;
  g.uv2[0] -= 2 * kPi;
  const auto at = refine_intersection_nearest(s1, s2, kNear, g);
  ASSERT_TRUE(at.has_value());
  EXPECT_GE(at->uv1[0], 0.0);
  EXPECT_LT(at->uv1[0], 2 * kPi);
  EXPECT_GE(at->uv2[0], 0.0);
  EXPECT_LT(at->uv2[0], 2 * kPi);
  EXPECT_TRUE(near(s1.point(at->uv1[0], at->uv1[1]), kNear, 1e-15));
}

TEST(IntersectionJet, RefineStaysInsideBoundedParameters) {
  // The x-axis cylinder cut to |x| <= 0.1 does not reach the reference point.
  const auto s1 = cylinder_x(-0.1, 0.1);
  const auto s2 = cylinder_z();
  // Newton is clamped at x = 0.1 and cannot satisfy the equations there.
  EXPECT_FALSE(refine_intersection_nearest(s1, s2, kNear, perturbed_guess()).has_value());
  // A reachable point is found, inside the bounds.
  const Vec3 q(0.05, 0.4958, 0.8684);
  IntersectionParameters g = parameters_of(q);
  g.uv1[1] = 0.09;
  const auto at = refine_intersection_nearest(s1, s2, q, g);
  ASSERT_TRUE(at.has_value());
  EXPECT_GE(at->uv1[1], -0.1);
  EXPECT_LE(at->uv1[1], 0.1);
  EXPECT_LE((s1.point(at->uv1[0], at->uv1[1]) - s2.point(at->uv2[0], at->uv2[1])).norm(), 1e-15);
}

TEST(IntersectionJet, RefineInPlaneLandsInThePlane) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const Vec3 o(0.1, 0.2, 0.95), n(0.3, 1.0, -0.2);
  const auto at = refine_intersection_in_plane(s1, s2, o, n, perturbed_guess());
  ASSERT_TRUE(at.has_value());
  const Vec3 p = s1.point(at->uv1[0], at->uv1[1]);
  EXPECT_NEAR((p - o).dot(n.normalized()), 0.0, 1e-15);
  EXPECT_LE((p - s2.point(at->uv2[0], at->uv2[1])).norm(), 1e-15);
  EXPECT_THROW(refine_intersection_in_plane(s1, s2, o, Vec3::Zero(), perturbed_guess()),
               InputRejected);
}

TEST(IntersectionJet, TouchingSurfacesAreUndefined) {
  // The plane z = 1 touches the cylinder y^2 + z^2 = 1 along a line.
  const auto s1 = cylinder_x();
  const auto s2 = plane_z1();
  const IntersectionParameters at{Vec2(kPi / 2, 0.3), Vec2(0.3, 0.0)};
  try {
    compute_intersection_jet(s1, s2, at, Vec3(1, 0, 0));
    ADD_FAILURE() << "no exception";
  } catch (const Undefined& e) {
    EXPECT_NE(std::string(e.what()).find("touch"), std::string::npos) << e.what();
  }
  IntersectionParameters guess = at;
  guess.uv1 += Vec2(0.01, 0.01);
  EXPECT_FALSE(refine_intersection_nearest(s1, s2, Vec3(0.3, 0, 1), guess).has_value());
  EXPECT_FALSE(
      refine_intersection_in_plane(s1, s2, Vec3(0.3, 0, 1), Vec3(1, 0, 0), guess).has_value());
}

TEST(IntersectionJet, SeedAtRightAngleToTheCurveIsUndefined) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  const CurveJet x = closed_form_jet(0.4);
  const Vec3 across = x.d1.cross(Vec3(0, 0, 1)).normalized();
  const SeedJet seed{x.p, across, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  EXPECT_THROW(compute_intersection_jet(s1, s2, parameters_of(x.p), seed), Undefined);
}

TEST(IntersectionJet, RejectsParametersThatAreNotAnIntersectionPoint) {
  const auto s1 = cylinder_x();
  const auto s2 = cylinder_z();
  IntersectionParameters at = parameters_of(kNear);
  at.uv2[1] += 0.01;
  EXPECT_THROW(compute_intersection_jet(s1, s2, at, Vec3::Zero()), InputRejected);
}

}  // namespace
}  // namespace c3d
