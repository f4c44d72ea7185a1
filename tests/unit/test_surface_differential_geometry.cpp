// Differential geometry of surfaces from exact jets: sphere, cylinder, the
// biquadratic Bezier saddle of the reference suite, the right helicoid, planes
// in awkward parametrizations, and the degenerate (singular) points.
#include "c3d/core/surface_differential_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "c3d/core/errors.h"
#include "vector_assertions.h"

namespace c3d {
namespace {

constexpr double kPi = std::numbers::pi;

using test::near;

::testing::AssertionResult parallel(const Vec3& a, const Vec3& b, double tol) {
  const double s = a.normalized().cross(b.normalized()).norm();
  if (s <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "[" << a.transpose() << "] not parallel to ["
                                       << b.transpose() << "]: sine " << s;
}

/// A surface given by a closed-form jet (to_occt is not needed here).
class ClosedFormSurface : public SurfaceGeometry {
 public:
  using JetFunction = std::function<SurfaceJet(double, double)>;
  ClosedFormSurface(JetFunction f, ParameterBounds b) : f_(std::move(f)), b_(b) {}
  ParameterBounds bounds() const override { return b_; }
  SurfaceJet jet(double u, double v) const override { return f_(u, v); }
  opencascade::handle<Geom_Surface> to_occt() const override { return {}; }

 private:
  JetFunction f_;
  ParameterBounds b_;
};

// x = R (cos v cos u, cos v sin u, sin v); N points outwards.
ClosedFormSurface sphere(double r) {
  return ClosedFormSurface(
      [r](double u, double v) {
        const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
        SurfaceJet j;
        j.p = r * Vec3(cv * cu, cv * su, sv);
        j.du = r * Vec3(-cv * su, cv * cu, 0);
        j.dv = r * Vec3(-sv * cu, -sv * su, cv);
        j.duu = r * Vec3(-cv * cu, -cv * su, 0);
        j.duv = r * Vec3(sv * su, -sv * cu, 0);
        j.dvv = r * Vec3(-cv * cu, -cv * su, -sv);
        j.duuu = r * Vec3(cv * su, -cv * cu, 0);
        j.duuv = r * Vec3(sv * cu, sv * su, 0);
        j.duvv = r * Vec3(cv * su, -cv * cu, 0);
        j.dvvv = r * Vec3(sv * cu, sv * su, -cv);
        return j;
      },
      ParameterBounds{0, 2 * kPi, -kPi / 2, kPi / 2});
}

// x = (R cos u, R sin u, v); N points outwards.
ClosedFormSurface cylinder(double r) {
  return ClosedFormSurface(
      [r](double u, double v) {
        const double cu = std::cos(u), su = std::sin(u);
        SurfaceJet j;
        j.p = Vec3(r * cu, r * su, v);
        j.du = Vec3(-r * su, r * cu, 0);
        j.dv = Vec3(0, 0, 1);
        j.duu = Vec3(-r * cu, -r * su, 0);
        j.duv = j.dvv = j.duuv = j.duvv = j.dvvv = Vec3::Zero();
        j.duuu = Vec3(r * su, -r * cu, 0);
        return j;
      },
      ParameterBounds{0, 2 * kPi, -3, 3});
}

// The biquadratic Bezier of reference/eval/saddle.jsonl (control[i][j], i along
// u): it is the graph z = x^2 - y^2 with x = 2u - 1, y = 2v - 1.
ClosedFormSurface saddle() {
  return ClosedFormSurface(
      [](double u, double v) {
        const double z[3][3] = {{0, 2, 0}, {-2, 0, -2}, {0, 2, 0}};
        auto b = [](int i, double t, int order) {
          const double s = 1 - t;
          const double value[3][3] = {{s * s, 2 * t * s, t * t}, {-2 * s, 2 - 4 * t, 2 * t}, {2, -4, 2}};
          return order > 2 ? 0.0 : value[order][i];
        };
        auto sum = [&](int ou, int ov) {
          Vec3 p = Vec3::Zero();
          for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) p += b(i, u, ou) * b(k, v, ov) * Vec3(i - 1, k - 1, z[i][k]);
          return p;
        };
        return SurfaceJet{sum(0, 0), sum(1, 0), sum(0, 1), sum(2, 0), sum(1, 1),
                          sum(0, 2), sum(3, 0), sum(2, 1), sum(1, 2), sum(0, 3)};
      },
      ParameterBounds{0, 1, 0, 1});
}

// The right helicoid x = (v cos u, v sin u, c u).
ClosedFormSurface helicoid(double c) {
  return ClosedFormSurface(
      [c](double u, double v) {
        const double cu = std::cos(u), su = std::sin(u);
        SurfaceJet j;
        j.p = Vec3(v * cu, v * su, c * u);
        j.du = Vec3(-v * su, v * cu, c);
        j.dv = Vec3(cu, su, 0);
        j.duu = Vec3(-v * cu, -v * su, 0);
        j.duv = Vec3(-su, cu, 0);
        j.dvv = Vec3::Zero();
        j.duuu = Vec3(v * su, -v * cu, 0);
        j.duuv = Vec3(-cu, -su, 0);
        j.duvv = j.dvvv = Vec3::Zero();
        return j;
      },
      ParameterBounds{-10, 10, -3, 3});
}

// The cone x = (v cos u, v sin u, v), singular at its apex v = 0.
SurfaceJet cone_apex() {
  SurfaceJet j;
  j.p = j.du = j.duu = j.duuu = j.duvv = j.dvvv = j.dvv = Vec3::Zero();
  j.dv = Vec3(1, 0, 1);
  j.duv = Vec3(0, 1, 0);
  j.duuv = Vec3(-1, 0, 0);
  return j;
}

Eigen::Matrix3d tilt() {
  return Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
}

void expect_consistent(const PrincipalCurvatures& pc, const SurfaceJet& j) {
  EXPECT_GE(pc.k1, pc.k2);
  EXPECT_TRUE(near(pc.point, j.p, 0.0));
  EXPECT_TRUE(near(pc.normal, compute_surface_normal(j), 0.0));
  EXPECT_NEAR(pc.dir1.norm(), 1.0, 1e-15);
  EXPECT_NEAR(pc.dir2.norm(), 1.0, 1e-15);
  EXPECT_NEAR(pc.dir1.dot(pc.normal), 0.0, 1e-15);
  EXPECT_NEAR(pc.dir1.dot(pc.dir2), 0.0, 1e-15);
  EXPECT_TRUE(near(pc.normal.cross(pc.dir1), pc.dir2, 1e-15));
  const double scale = std::abs(pc.k1) + std::abs(pc.k2) + 1e-300;
  EXPECT_NEAR(compute_normal_curvature(j, pc.dir1), pc.k1, 1e-14 * scale);
  EXPECT_NEAR(compute_normal_curvature(j, pc.dir2), pc.k2, 1e-14 * scale);
  EXPECT_NEAR(pc.gaussian, pc.k1 * pc.k2, 1e-14 * scale * scale);
  EXPECT_NEAR(pc.mean, 0.5 * (pc.k1 + pc.k2), 1e-14 * scale);
  // Euler's formula k_n(phi) = k1 cos^2 phi + k2 sin^2 phi.
  for (double phi : {0.3, 1.0, 2.2}) {
    const Vec3 w = 2.5 * (std::cos(phi) * pc.dir1 + std::sin(phi) * pc.dir2);
    const double euler = pc.k1 * std::cos(phi) * std::cos(phi) + pc.k2 * std::sin(phi) * std::sin(phi);
    EXPECT_NEAR(compute_normal_curvature(j, w), euler, 1e-14 * scale);
  }
}

TEST(SurfaceDifferentialGeometry, SphereIsUmbilicWithCurvatureOneOverRadius) {
  const double r = 2.5;
  const ClosedFormSurface s = sphere(r);
  for (auto [u, v] : {std::pair{0.3, 0.2}, std::pair{2.0, -1.2}, std::pair{5.0, 1.5}}) {
    const SurfaceJet j = s.jet(u, v);
    const PrincipalCurvatures pc = compute_principal_curvatures(j);
    // Outward normal: the sphere bends away from it.
    EXPECT_NEAR(pc.k1, -1 / r, 1e-15);
    EXPECT_NEAR(pc.k2, -1 / r, 1e-15);
    EXPECT_NEAR(pc.gaussian, 1 / (r * r), 1e-15);
    EXPECT_NEAR(pc.mean, -1 / r, 1e-15);
    EXPECT_EQ(pc.classification, "umbilic");
    EXPECT_TRUE(near(pc.dir1, j.du.normalized(), 1e-15));
    EXPECT_TRUE(near(pc.normal, j.p / r, 1e-15));
    expect_consistent(pc, j);
    const MeusnierSphere m = compute_meusnier_sphere(j, j.du + 0.3 * j.dv);
    EXPECT_TRUE(near(m.center, Vec3::Zero(), 1e-14));
    EXPECT_NEAR(m.radius, r, 1e-14);
  }
}

// Regression: a sphere within rounding of its parametrization's pole (x_u tiny
// but not zero) was classified "planar" because the chart's blown-up second
// derivatives swamped the zero tolerance.
TEST(SurfaceDifferentialGeometry, SphereNearItsPoleIsStillUmbilic) {
  const double r = 0.3;
  const double half_pi = std::numbers::pi / 2;
  for (double v : {half_pi, half_pi - 1e-15, half_pi - 1e-12, -half_pi}) {
    const SurfaceJet j = sphere(r).jet(0.7, v);
    const PrincipalCurvatures pc = compute_principal_curvatures(j);
    EXPECT_EQ(pc.classification, "umbilic") << "v = " << v;
    EXPECT_NEAR(pc.k1, -1 / r, 1e-9) << "v = " << v;
    EXPECT_NEAR(pc.k2, -1 / r, 1e-9) << "v = " << v;
  }
}

TEST(SurfaceDifferentialGeometry, CylinderIsParabolic) {
  for (double r : {1e-6, 0.5, 1e6}) {
    const SurfaceJet j = cylinder(r).jet(0.8, 1.5);
    const PrincipalCurvatures pc = compute_principal_curvatures(j);
    EXPECT_EQ(pc.k1, 0.0);
    EXPECT_NEAR(pc.k2, -1 / r, 1e-15 / r);
    EXPECT_EQ(pc.classification, "parabolic");
    EXPECT_TRUE(parallel(pc.dir1, Vec3::UnitZ(), 1e-15));  // along the rulings
    EXPECT_TRUE(parallel(pc.dir2, j.du, 1e-15));
    expect_consistent(pc, j);
    // The Meusnier sphere of the circle direction is the circle's own.
    const MeusnierSphere m = compute_meusnier_sphere(j, j.du);
    EXPECT_TRUE(near(m.center, Vec3(0, 0, 1.5), 1e-15 * r));
    EXPECT_NEAR(m.radius, r, 1e-15 * r);
    EXPECT_THROW(compute_meusnier_sphere(j, Vec3::UnitZ()), Undefined);
  }
}

TEST(SurfaceDifferentialGeometry, SaddleMatchesReferenceSuite) {
  // reference/eval/saddle: the point [0.2, 0.1, 0.03] is (u, v) = (0.6, 0.55).
  const SurfaceJet j = saddle().jet(0.6, 0.55);
  EXPECT_TRUE(near(j.p, Vec3(0.2, 0.1, 0.03), 1e-15));
  const PrincipalCurvatures pc = compute_principal_curvatures(j);
  EXPECT_NEAR(pc.gaussian, -2.7777777777777777, 1e-8 * 2.7777777777777777);
  EXPECT_NEAR(std::abs(pc.mean), 0.09128709291752768, 1e-8);
  EXPECT_NEAR(std::abs(pc.k1), 1.5778777015563765, 1e-8);
  EXPECT_NEAR(std::abs(pc.k2), 1.7604518873914319, 1e-8);
  EXPECT_EQ(pc.classification, "hyperbolic");
  // Closed form of the graph z = x^2 - y^2 with the upward normal (x_u x x_v
  // has z = 4 > 0): K = -4/w^2, H = (2(1 + 4y^2) - 2(1 + 4x^2))/(2 w^(3/2)),
  // w = 1 + 4x^2 + 4y^2.
  const double x = 0.2, y = 0.1, w = 1 + 4 * x * x + 4 * y * y;
  EXPECT_NEAR(pc.gaussian, -4 / (w * w), 1e-14);
  EXPECT_NEAR(pc.mean, (2 * (1 + 4 * y * y) - 2 * (1 + 4 * x * x)) / (2 * std::pow(w, 1.5)), 1e-15);
  EXPECT_GT(pc.normal.z(), 0.0);
  expect_consistent(pc, j);
}

TEST(SurfaceDifferentialGeometry, HelicoidIsMinimalWithClosedFormGaussianCurvature) {
  const double c = 0.7;
  const ClosedFormSurface h = helicoid(c);
  for (auto [u, v] : {std::pair{0.0, 0.0}, std::pair{0.4, 1.3}, std::pair{-2.0, -2.5}}) {
    const SurfaceJet j = h.jet(u, v);
    const PrincipalCurvatures pc = compute_principal_curvatures(j);
    const double w = v * v + c * c;
    EXPECT_NEAR(pc.gaussian, -c * c / (w * w), 1e-15);
    EXPECT_NEAR(pc.mean, 0.0, 1e-15);
    EXPECT_NEAR(pc.k1, c / w, 1e-15);
    EXPECT_NEAR(pc.k2, -c / w, 1e-15);
    EXPECT_EQ(pc.classification, "hyperbolic");
    expect_consistent(pc, j);
    // The meridians (rulings, along x_v) and the helices (along x_u) are
    // asymptotic: normal curvature 0.
    EXPECT_NEAR(compute_normal_curvature(j, j.dv), 0.0, 1e-16);
    EXPECT_NEAR(compute_normal_curvature(j, j.du), 0.0, 1e-16);
    EXPECT_THROW(compute_meusnier_sphere(j, j.dv), Undefined);
  }
}

TEST(SurfaceDifferentialGeometry, PlanesArePlanarInAnyParametrization) {
  // Polar coordinates on z = 0.
  SurfaceJet polar;
  const double u = 0.7, v = 1.9;
  polar.p = Vec3(v * std::cos(u), v * std::sin(u), 0);
  polar.du = Vec3(-v * std::sin(u), v * std::cos(u), 0);
  polar.dv = Vec3(std::cos(u), std::sin(u), 0);
  polar.duu = Vec3(-v * std::cos(u), -v * std::sin(u), 0);
  polar.duv = Vec3(-std::sin(u), std::cos(u), 0);
  polar.dvv = polar.duuu = polar.duuv = polar.duvv = polar.dvvv = Vec3::Zero();
  // A tilted plane, x = o + R (u + u^2, v + u v, 0) at (0.3, -0.4).
  const Eigen::Matrix3d r = tilt();
  SurfaceJet tilted;
  tilted.p = Vec3(1, 2, 3) + r * Vec3(0.3 + 0.09, -0.4 - 0.12, 0);
  tilted.du = r * Vec3(1.6, -0.4, 0);
  tilted.dv = r * Vec3(0, 1.3, 0);
  tilted.duu = r * Vec3(2, 0, 0);
  tilted.duv = r * Vec3(0, 1, 0);
  tilted.dvv = tilted.duuu = tilted.duuv = tilted.duvv = tilted.dvvv = Vec3::Zero();
  for (const SurfaceJet& j : {polar, tilted}) {
    const PrincipalCurvatures pc = compute_principal_curvatures(j);
    EXPECT_EQ(pc.classification, "planar");
    EXPECT_NEAR(pc.k1, 0.0, 1e-15);
    EXPECT_NEAR(pc.k2, 0.0, 1e-15);
    EXPECT_TRUE(near(pc.dir1, j.du.normalized(), 1e-15));
    EXPECT_TRUE(near(pc.dir2, pc.normal.cross(pc.dir1), 1e-15));
    EXPECT_THROW(compute_meusnier_sphere(j, j.du), Undefined);
  }
}

TEST(SurfaceDifferentialGeometry, NormalCurvatureRejectsNonTangentDirections) {
  const SurfaceJet j = sphere(1.0).jet(0.3, 0.4);
  const Vec3 n = compute_surface_normal(j);
  EXPECT_THROW(compute_normal_curvature(j, j.du + 1e-3 * n), InputRejected);
  EXPECT_THROW(compute_normal_curvature(j, n), InputRejected);
  EXPECT_THROW(compute_normal_curvature(j, Vec3::Zero()), InputRejected);
  EXPECT_THROW(compute_meusnier_sphere(j, n), InputRejected);
  // Within the tolerance 1e-7 the direction counts as tangent.
  EXPECT_NEAR(compute_normal_curvature(j, j.du.normalized() + 1e-9 * n), -1.0, 1e-14);
}

TEST(SurfaceDifferentialGeometry, SurfaceFrameIsTangentNormalBinormal) {
  const SurfaceJet j = saddle().jet(0.25, 0.8);
  const SurfaceFrame f = compute_surface_frame(j);
  EXPECT_TRUE(near(f.origin, j.p, 0.0));
  EXPECT_TRUE(near(f.tangent, j.du.normalized(), 1e-15));
  EXPECT_TRUE(near(f.normal, j.du.cross(j.dv).normalized(), 1e-15));
  EXPECT_TRUE(near(f.binormal, f.normal.cross(f.tangent), 1e-15));
  EXPECT_NEAR(f.tangent.cross(f.normal).dot(f.binormal), -1.0, 1e-15);  // (t, N, b) = (t, N, N x t)
  EXPECT_NEAR(f.tangent.cross(f.binormal).dot(f.normal), 1.0, 1e-15);   // (t, b, N) right-handed
}

TEST(SurfaceDifferentialGeometry, SingularPointIsUndefined) {
  const SurfaceJet apex = cone_apex();
  EXPECT_THROW(compute_surface_normal(apex), Undefined);
  EXPECT_THROW(compute_principal_curvatures(apex), Undefined);
  EXPECT_THROW(compute_surface_frame(apex), Undefined);
  EXPECT_THROW(compute_normal_curvature(apex, Vec3(1, 0, 1)), Undefined);
  try {
    compute_principal_curvatures(apex);
  } catch (const Undefined& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
  SurfaceJet nan = sphere(1).jet(0.1, 0.2);
  nan.duv.y() = std::nan("");
  EXPECT_THROW(compute_principal_curvatures(nan), Undefined);
}

}  // namespace
}  // namespace c3d
