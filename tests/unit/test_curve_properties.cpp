// Properties of the curve differential geometry over every curve kind of the
// construction language, built through scenes (style.md §14: one check over
// all inputs): B-spline, interpolated curve, circle, ellipse, helices of both
// hands, the intersection curve of two cylinders, a plane's section of a
// cylinder solid (an ellipse), the projection of a B-spline and the helix of a
// helical sweep of a point.
//
// At several glued points of each curve:
//  * the Frenet frame is orthonormal and right-handed (b = t x n) to 1e-12;
//  * the curvature circle has second-order contact: the distance of the curve
//    points x(t +- h) from it is O(h^3), so it falls by ~8 as h halves;
//  * the osculating sphere has third-order contact: O(h^4), ~16 per halving;
//  * on planar curves the Meusnier point and the osculating sphere are
//    undefined, saying why.
// Then closed forms (circle, helices of both hands, by parameter and height),
// invariance under reparametrization (reversed control points, reversed
// helix axis) and the undefined and rejected cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

using nlohmann::json;

constexpr double kFrameTolerance = 1e-12;

struct CurveCase {
  std::string name;
  std::string scene;  // defines the curve "c"
  bool planar;        // torsion 0 everywhere
};

const char* const kBsplinePoints = R"(
{"op": "point", "id": "C0", "at": [0.0, 0.0, 0.0]}
{"op": "point", "id": "C1", "at": [1.0, 2.0, 0.5]}
{"op": "point", "id": "C2", "at": [2.0, -1.0, 1.5]}
{"op": "point", "id": "C3", "at": [3.0, 1.0, -0.5]}
{"op": "point", "id": "C4", "at": [4.0, 0.0, 1.0]}
)";

const char* const kTwoCylinders = R"(
{"op": "point", "id": "X0", "at": [-3, 0, 0]}
{"op": "point", "id": "X1", "at": [3, 0, 0]}
{"op": "point", "id": "Z0", "at": [0, 0, -3]}
{"op": "point", "id": "Z1", "at": [0, 0, 3]}
{"op": "cylinder", "id": "cx", "axis": ["X0", "X1"], "radius": 1.0}
{"op": "cylinder", "id": "cz", "axis": ["Z0", "Z1"], "radius": 0.5}
)";

const char* const kTiltedAxis = R"(
{"op": "point", "id": "A0", "at": [0.1, -0.2, 0.0]}
{"op": "point", "id": "A1", "at": [0.3, 0.1, 1.0]}
{"op": "line", "id": "ax", "through": ["A0", "A1"]}
{"op": "point", "id": "Q", "at": [2.0, 0.0, 0.3]}
)";

std::vector<CurveCase> all_curves() {
  const std::string bspline = kBsplinePoints;
  return {
      {"bspline",
       bspline + R"({"op": "bspline", "id": "c", "control": ["C0", "C1", "C2", "C3", "C4"]})",
       false},
      {"interpolate",
       bspline + R"({"op": "interpolate", "id": "c", "through": ["C0", "C1", "C2", "C3", "C4"]})",
       false},
      {"circle", R"(
{"op": "point", "id": "A", "at": [1.0, 0.0, 0.0]}
{"op": "point", "id": "B", "at": [0.0, 2.0, 1.0]}
{"op": "point", "id": "C", "at": [-1.0, 0.5, 2.0]}
{"op": "circle", "id": "c", "through": ["A", "B", "C"]}
)",
       true},
      {"ellipse", R"(
{"op": "point", "id": "O", "at": [0.5, 0.2, -0.3]}
{"op": "point", "id": "M", "at": [3.5, 0.2, 0.7]}
{"op": "point", "id": "m", "at": [0.5, 2.2, 0.7]}
{"op": "ellipse", "id": "c", "center": "O", "major": "M", "minor": "m"}
)",
       true},
      {"helix_right",
       std::string(kTiltedAxis) +
           R"({"op": "helix", "id": "c", "axis": "ax", "point": "Q", "parameter": 0.5, "angle": 720})",
       false},
      {"helix_left",
       std::string(kTiltedAxis) +
           R"({"op": "helix", "id": "c", "axis": "ax", "point": "Q", "parameter": -0.4, "angle": 500})",
       false},
      {"two_cylinders",
       std::string(kTwoCylinders) + R"({"op": "intersect", "id": "c", "of": ["cx", "cz"], "index": 0})",
       false},
      {"plane_cylinder", R"(
{"op": "point", "id": "A", "at": [0, 0, -3]}
{"op": "point", "id": "B", "at": [0, 0, 3]}
{"op": "cylinder", "id": "cyl", "axis": ["A", "B"], "radius": 1.0}
{"op": "point", "id": "P1", "at": [0, 0, 0]}
{"op": "point", "id": "P2", "at": [1, 0, 0.5]}
{"op": "point", "id": "P3", "at": [0, 1, 0.2]}
{"op": "plane", "id": "pl", "through": ["P1", "P2", "P3"]}
{"op": "intersect", "id": "c", "of": ["pl", "cyl"]}
)",
       true},
      {"project_bspline",
       bspline + R"(
{"op": "bspline", "id": "b", "control": ["C0", "C1", "C2", "C3", "C4"]}
{"op": "point", "id": "N0", "at": [0.0, 0.0, 0.0]}
{"op": "point", "id": "N1", "at": [1.0, 0.0, 0.3]}
{"op": "point", "id": "N2", "at": [0.0, 1.0, -0.4]}
{"op": "plane", "id": "pl", "through": ["N0", "N1", "N2"]}
{"op": "project", "id": "c", "object": "b", "onto": "pl"}
)",
       true},
      {"helical_sweep_point",
       std::string(kTiltedAxis) +
           R"({"op": "helical_sweep", "id": "c", "axis": "ax", "profile": "Q", "height": 3.0, "angle": 540})",
       false},
  };
}

CurvePtr curve_of(const Scene& s, const char* id) {
  const CurvePtr c = as_curve(s.value_of(id));
  if (!c) throw std::runtime_error(std::string("'") + id + "' is not a curve");
  return c;
}

/// Distance of q from the circle (centre, unit normal, radius).
double distance_to_circle(const Vec3& q, const Vec3& centre, const Vec3& normal, double radius) {
  const Vec3 d = q - centre;
  const double h = d.dot(normal);
  return std::hypot((d - h * normal).norm() - radius, h);
}

/// The larger distance of x(t - h) and x(t + h) from a set (circle, sphere).
template <class Distance>
double two_sided(const CurveGeometry& c, double t, double h, Distance distance) {
  return std::max(distance(c.point(t - h)), distance(c.point(t + h)));
}

struct ContactOrder {
  double d[3];      // distances at h, h/2, h/4
  double ratio[2];  // d[0]/d[1], d[1]/d[2]
};

template <class Distance>
ContactOrder contact(const CurveGeometry& c, double t, double h, Distance distance) {
  ContactOrder o;
  for (int i = 0; i < 3; ++i) o.d[i] = two_sided(c, t, h / (1 << i), distance);
  o.ratio[0] = o.d[0] / o.d[1];
  o.ratio[1] = o.d[1] / o.d[2];
  return o;
}

/// Contact of order n (distance O(h^(n+1))): each halving divides the distance
/// by at least 2^(n+1) * 0.8 (higher-order contact is allowed), unless the
/// distance is at rounding level already (the curve is that circle or sphere).
::testing::AssertionResult has_contact_order(const ContactOrder& o, int n, double scale) {
  const double floor = 1e-12 * scale;
  if (o.d[0] <= floor) return ::testing::AssertionSuccess();
  const double need = 0.8 * std::pow(2.0, n + 1);
  // Below the floor the ratio is rounding noise; only the resolved ones count.
  const bool ok0 = o.ratio[0] >= need || o.d[1] <= floor;
  const bool ok1 = o.ratio[1] >= need || o.d[2] <= floor;
  if (ok0 && ok1) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "contact of order " << n << " needs ratios >= " << need << "; distances " << o.d[0]
         << ", " << o.d[1] << ", " << o.d[2] << ", ratios " << o.ratio[0] << ", " << o.ratio[1];
}

bool contains_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

/// h, shortened so that t +- h stays inside the range of a bounded curve.
double step(const CurveGeometry& c, double t, double h) {
  if (c.is_periodic()) return h;
  return std::min({h, 0.9 * (t - c.first_parameter()), 0.9 * (c.last_parameter() - t)});
}

void PrintTo(const CurveCase& c, std::ostream* os) { *os << c.name; }

class EveryCurve : public ::testing::TestWithParam<CurveCase> {};

TEST_P(EveryCurve, FrameCircleAndSphereAtGluedPoints) {
  const CurveCase& cc = GetParam();
  Scene s(cc.scene);
  const CurvePtr curve = curve_of(s, "c");
  const double a = curve->first_parameter(), b = curve->last_parameter();
  int index = 0;
  for (double fraction : {0.13, 0.41, 0.77}) {
    const double t = a + fraction * (b - a);
    const std::string n = std::to_string(index++);
    SCOPED_TRACE(cc.name + " at t = " + std::to_string(t));
    const std::string P = "gP" + n, F = "gF" + n, K = "gK" + n, S = "gS" + n, M = "gM" + n;
    s.c.apply(json{{"op", "point_on"}, {"id", P}, {"object", "c"}, {"t", t}});
    for (const auto& [op, id] : std::vector<std::pair<std::string, std::string>>{
             {"frenet_frame", F}, {"curvature_circle", K}, {"osculating_sphere", S},
             {"meusnier_point", M}, {"curvature", "gk" + n}, {"torsion", "gw" + n},
             {"curvature_center", "gc" + n}})
      s.c.apply(json{{"op", op}, {"id", id}, {"curve", "c"}, {"point", P}});

    // The frame: orthonormal and right-handed to 1e-12.
    ASSERT_TRUE(s.defined(F)) << s.reason(F);
    const Vec3 x = s.vec(F, "origin"), tan = s.vec(F, "tangent"), nor = s.vec(F, "normal"),
               bin = s.vec(F, "binormal");
    EXPECT_NEAR(tan.norm(), 1.0, kFrameTolerance);
    EXPECT_NEAR(nor.norm(), 1.0, kFrameTolerance);
    EXPECT_NEAR(bin.norm(), 1.0, kFrameTolerance);
    EXPECT_NEAR(tan.dot(nor), 0.0, kFrameTolerance);
    EXPECT_NEAR(tan.dot(bin), 0.0, kFrameTolerance);
    EXPECT_NEAR(nor.dot(bin), 0.0, kFrameTolerance);
    EXPECT_VEC_NEAR(tan.cross(nor), bin, kFrameTolerance);
    EXPECT_VEC_NEAR(x, s.point(P), 1e-12 * std::max(1.0, x.norm()));
    // The tangent points along x'(t), the direction of increasing parameter.
    const CurveJet j = curve->jet(t);
    EXPECT_VEC_NEAR(tan, j.d1.normalized(), kFrameTolerance);
    // The normal points towards the centre of curvature, in the osculating
    // plane: x'' lies in span(t, n) with a positive n component.
    EXPECT_GT(j.d2.dot(nor), 0.0);
    EXPECT_NEAR(j.d2.dot(bin), 0.0, 1e-12 * j.d2.norm());

    const double kappa = s.num(F, "curvature"), tau = s.num(F, "torsion");
    ASSERT_GT(kappa, 0.0);
    const double rho = 1.0 / kappa;
    EXPECT_NEAR(s.value("gk" + n), kappa, 1e-14 * kappa);
    EXPECT_NEAR(s.value("gw" + n), tau, 1e-14 * std::max(std::abs(tau), kappa));
    if (cc.planar) {
      EXPECT_EQ(tau, 0.0);
    } else {
      EXPECT_NE(tau, 0.0);
    }

    // Curvature circle: centre x + rho n, radius rho, in the osculating plane,
    // and second-order contact.
    ASSERT_TRUE(s.defined(K)) << s.reason(K);
    const Vec3 centre = s.vec(K, "center"), axis = s.vec(K, "normal");
    const double radius = s.num(K, "radius");
    const double scale = std::max(rho, x.norm());
    EXPECT_NEAR(radius, rho, 1e-13 * rho);
    EXPECT_VEC_NEAR(centre, x + rho * nor, 1e-12 * scale);
    EXPECT_VEC_NEAR(s.point("gc" + n), centre, 1e-12 * scale);
    EXPECT_NEAR(std::abs(axis.dot(bin)), 1.0, 1e-12);
    // Steps in arc length delta = rho/50 .. rho/200 (h = delta / |x'|).
    const double h = step(*curve, t, 0.02 * rho / j.d1.norm());
    const ContactOrder circle = contact(*curve, t, h, [&](const Vec3& q) {
      return distance_to_circle(q, centre, axis, radius);
    });
    EXPECT_TRUE(has_contact_order(circle, 2, scale));

    if (cc.planar) {
      // No osculating sphere on a planar curve; the reason says so.
      EXPECT_FALSE(s.defined(M));
      EXPECT_FALSE(s.defined(S));
      EXPECT_TRUE(contains_any(s.reason(M), {"planar", "torsion"})) << s.reason(M);
      EXPECT_TRUE(contains_any(s.reason(S), {"planar", "torsion"})) << s.reason(S);
      std::cout << "[ contact  ] " << cc.name << " t=" << t << " circle d(h)=" << circle.d[0]
                << " ratios " << circle.ratio[0] << " " << circle.ratio[1] << "\n";
      continue;
    }
    // Osculating sphere: centre the Meusnier point, through x, third-order contact.
    ASSERT_TRUE(s.defined(M)) << s.reason(M);
    ASSERT_TRUE(s.defined(S)) << s.reason(S);
    const Vec3 m = s.vec(S, "center");
    const double R = s.num(S, "radius");
    EXPECT_VEC_NEAR(m, s.point(M), 1e-12 * std::max(R, m.norm()));
    EXPECT_NEAR(R, (m - x).norm(), 1e-12 * R);
    EXPECT_GE(R, rho * (1 - 1e-12));  // the sphere holds the curvature circle
    // Its centre lies on the curvature axis: m - centre is along b.
    EXPECT_LE(((m - centre) - (m - centre).dot(bin) * bin).norm(), 1e-11 * std::max(R, 1.0));
    const double hs = step(*curve, t, 0.03 * rho / j.d1.norm());
    const ContactOrder sphere =
        contact(*curve, t, hs, [&](const Vec3& q) { return std::abs((q - m).norm() - R); });
    EXPECT_TRUE(has_contact_order(sphere, 3, std::max(R, m.norm())));
    std::cout << "[ contact  ] " << cc.name << " t=" << t << " circle d(h)=" << circle.d[0]
              << " ratios " << circle.ratio[0] << " " << circle.ratio[1]
              << "; sphere d(h)=" << sphere.d[0] << " ratios " << sphere.ratio[0] << " "
              << sphere.ratio[1] << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(CurveProperties, EveryCurve, ::testing::ValuesIn(all_curves()),
                         [](const ::testing::TestParamInfo<CurveCase>& i) { return i.param.name; });

// ---- invariance under reparametrization ----

TEST(CurveProperties, ReversedControlPointsGiveTheSameCurvatureAndTorsion) {
  Scene s(std::string(kBsplinePoints) + R"(
{"op": "bspline", "id": "b", "control": ["C0", "C1", "C2", "C3", "C4"]}
{"op": "bspline", "id": "r", "control": ["C4", "C3", "C2", "C1", "C0"]}
)");
  // Not at the interior knot t = 0.5: there x''' jumps, and the torsion has a
  // value from each side (the reversed curve evaluates the other side).
  for (double t : {0.1, 0.35, 0.62, 0.8}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const std::string n = std::to_string(int(t * 100));
    const std::string P = std::string("P").append(n);
    s.c.apply(json{{"op", "point_on"}, {"id", P}, {"object", "b"}, {"t", t}});
    const Vec3 p = s.point(P);
    // The same point glued on the reversed curve (at parameter 1 - t).
    const std::string Q = std::string("Q").append(n);
    s.c.apply(json{{"op", "point_on"}, {"id", Q}, {"object", "r"}, {"near", {p.x(), p.y(), p.z()}}});
    ASSERT_VEC_NEAR(s.point(Q), p, 1e-12);
    const std::string Fb = "Fb" + P, Fr = "Fr" + P, Mb = "Mb" + P, Mr = "Mr" + P;
    s.c.apply(json{{"op", "frenet_frame"}, {"id", Fb}, {"curve", "b"}, {"point", P}});
    s.c.apply(json{{"op", "frenet_frame"}, {"id", Fr}, {"curve", "r"}, {"point", Q}});
    s.c.apply(json{{"op", "meusnier_point"}, {"id", Mb}, {"curve", "b"}, {"point", P}});
    s.c.apply(json{{"op", "meusnier_point"}, {"id", Mr}, {"curve", "r"}, {"point", Q}});
    const double kb = s.num(Fb, "curvature"), kr = s.num(Fr, "curvature");
    const double wb = s.num(Fb, "torsion"), wr = s.num(Fr, "torsion");
    EXPECT_NEAR(kr, kb, 1e-12 * kb);
    EXPECT_NEAR(wr, wb, 1e-12 * std::abs(wb));  // the sign of the torsion does not change
    EXPECT_NE(wb, 0.0);
    // Reversal flips the tangent and the binormal, keeps the normal.
    EXPECT_VEC_NEAR(s.vec(Fr, "tangent"), -s.vec(Fb, "tangent"), 1e-12);
    EXPECT_VEC_NEAR(s.vec(Fr, "normal"), s.vec(Fb, "normal"), 1e-12);
    EXPECT_VEC_NEAR(s.vec(Fr, "binormal"), -s.vec(Fb, "binormal"), 1e-12);
    // The osculating sphere is a property of the point set.
    const Vec3 mb = s.point(Mb);
    EXPECT_VEC_NEAR(s.point(Mr), mb, 1e-11 * std::max(1.0, mb.norm()));
  }
}

TEST(CurveProperties, HelixWithReversedAxisIsTheSameHelixBackwards) {
  // Axis -a with parameter c runs the helix of axis a and parameter c
  // backwards: same handedness, same curvature and torsion. Here
  // h2(sigma) = h1(4 pi - sigma).
  Scene t(R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 1]}
{"op": "line", "id": "up", "through": ["A", "B"]}
{"op": "line", "id": "down", "through": ["B", "A"]}
{"op": "point", "id": "Q", "at": [2, 0, 0]}
{"op": "point", "id": "Q2", "at": [2, 0, 6.283185307179586]}
{"op": "helix", "id": "h1", "axis": "up", "point": "Q", "parameter": 0.5, "angle": 720}
{"op": "helix", "id": "h2", "axis": "down", "point": "Q2", "parameter": 0.5, "angle": 720}
)");
  for (double sigma : {0.7, 2.0, 4.1}) {
    const std::string n = std::to_string(int(sigma * 10));
    t.c.apply(json{{"op", "point_on"}, {"id", "P" + n}, {"object", "h1"}, {"t", sigma}});
    const Vec3 p = t.point("P" + n);
    t.c.apply(json{{"op", "point_on"}, {"id", "R" + n}, {"object", "h2"}, {"near", {p.x(), p.y(), p.z()}}});
    ASSERT_VEC_NEAR(t.point("R" + n), p, 1e-12);
    t.c.apply(json{{"op", "frenet_frame"}, {"id", "F" + n}, {"curve", "h1"}, {"point", "P" + n}});
    t.c.apply(json{{"op", "frenet_frame"}, {"id", "G" + n}, {"curve", "h2"}, {"point", "R" + n}});
    EXPECT_NEAR(t.num("G" + n, "curvature"), t.num("F" + n, "curvature"), 1e-15);
    EXPECT_NEAR(t.num("G" + n, "torsion"), t.num("F" + n, "torsion"), 1e-15);
    EXPECT_GT(t.num("G" + n, "torsion"), 0.0);
    EXPECT_VEC_NEAR(t.vec("G" + n, "tangent"), -t.vec("F" + n, "tangent"), 1e-12);
    EXPECT_VEC_NEAR(t.vec("G" + n, "normal"), t.vec("F" + n, "normal"), 1e-12);
  }
}

// ---- closed forms ----

TEST(CurveProperties, CircleHasCurvatureOneOverRadiusAndNoTorsion) {
  for (double r : {0.01, 1.0, 2.5, 300.0}) {
    SCOPED_TRACE("r = " + std::to_string(r));
    const Vec3 c(1, 2, 3), dir = Vec3(1, -2, 0.5).normalized();
    const Vec3 p = c + r * dir;
    Scene s;
    s.c.apply(json{{"op", "point"}, {"id", "C"}, {"at", {c.x(), c.y(), c.z()}}});
    s.c.apply(json{{"op", "point"}, {"id", "A"}, {"at", {p.x(), p.y(), p.z()}}});
    s.c.apply(json{{"op", "point"}, {"id", "B"}, {"at", {1.3, 2.4, 4.0}}});
    s.c.apply(json{{"op", "circle"}, {"id", "k"}, {"center", "C"}, {"point", "A"}, {"plane_point", "B"}});
    for (double t : {0.0, 1.0, 2.5, 4.0, 6.0}) {
      const std::string n = std::to_string(int(t * 10));
      s.c.apply(json{{"op", "point_on"}, {"id", "P" + n}, {"object", "k"}, {"t", t}});
      s.c.apply(json{{"op", "frenet_frame"}, {"id", "F" + n}, {"curve", "k"}, {"point", "P" + n}});
      s.c.apply(json{{"op", "curvature_center"}, {"id", "M" + n}, {"curve", "k"}, {"point", "P" + n}});
      EXPECT_NEAR(s.num("F" + n, "curvature"), 1.0 / r, 1e-12 / r);
      EXPECT_EQ(s.num("F" + n, "torsion"), 0.0);
      EXPECT_VEC_NEAR(s.point("M" + n), c, 1e-12 * std::max(r, c.norm()));
    }
  }
}

struct HelixCase {
  double r, c;
};

TEST(CurveProperties, HelicesOfBothHandsMatchTheClosedForm) {
  for (const HelixCase hc : {HelixCase{2.0, 0.5}, HelixCase{2.0, -0.5}, HelixCase{1.5, 2.0},
                             HelixCase{0.3, -4.0}, HelixCase{5.0, 0.01}}) {
    SCOPED_TRACE("r = " + std::to_string(hc.r) + ", c = " + std::to_string(hc.c));
    const double w = hc.r * hc.r + hc.c * hc.c;
    const double kappa = hc.r / w, tau = hc.c / w;
    Scene s(kTiltedAxis);
    // Q at distance r from the axis (through A0 along A1 - A0).
    const Vec3 a0(0.1, -0.2, 0.0), dir = Vec3(0.2, 0.3, 1.0).normalized();
    const Vec3 radial = dir.cross(Vec3(1, 0, 0)).normalized();
    const Vec3 q = a0 + 0.7 * dir + hc.r * radial;
    s.c.apply(json{{"op", "point"}, {"id", "S"}, {"at", {q.x(), q.y(), q.z()}}});
    s.c.apply(json{{"op", "helix"}, {"id", "hp"}, {"axis", "ax"}, {"point", "S"}, {"parameter", hc.c}});
    s.c.apply(json{{"op", "helix"}, {"id", "hh"}, {"axis", "ax"}, {"point", "S"},
                   {"height", 2 * std::numbers::pi * hc.c}});
    s.c.apply(json{{"op", "helical_sweep"}, {"id", "hs"}, {"axis", "ax"}, {"profile", "S"},
                   {"parameter", hc.c}, {"angle", 720}});
    for (const char* h : {"hp", "hh", "hs"}) {
      for (double t : {0.3, 2.0, 5.5, 11.0}) {
        const std::string n = std::string(h) + std::to_string(int(t * 10));
        s.c.apply(json{{"op", "point_on"}, {"id", "P" + n}, {"object", h}, {"t", t}});
        s.c.apply(json{{"op", "curvature"}, {"id", "k" + n}, {"curve", h}, {"point", "P" + n}});
        s.c.apply(json{{"op", "torsion"}, {"id", "w" + n}, {"curve", h}, {"point", "P" + n}});
        s.c.apply(json{{"op", "meusnier_point"}, {"id", "M" + n}, {"curve", h}, {"point", "P" + n}});
        s.c.apply(json{{"op", "curvature_center"}, {"id", "C" + n}, {"curve", h}, {"point", "P" + n}});
        EXPECT_NEAR(s.value("k" + n), kappa, 1e-12 * kappa) << n;
        EXPECT_NEAR(s.value("w" + n), tau, 1e-12 * std::abs(tau)) << n;
        // rho' = 0 on a helix: the Meusnier point is the centre of curvature,
        // at distance c^2/r from the axis on the far side.
        const Vec3 m = s.point("M" + n), p = s.point("P" + n);
        EXPECT_VEC_NEAR(m, s.point("C" + n), 1e-12 * std::max(1.0, w / hc.r));
        const Vec3 foot = a0 + (p - a0).dot(dir) * dir, mfoot = a0 + (m - a0).dot(dir) * dir;
        EXPECT_NEAR((m - mfoot).norm(), hc.c * hc.c / hc.r, 1e-12 * std::max(1.0, w / hc.r));
        EXPECT_NEAR((foot - mfoot).norm(), 0.0, 1e-12 * std::max(1.0, w / hc.r));
        EXPECT_LT((m - foot).dot(p - foot), 1e-12);
      }
    }
  }
}

// ---- undefined and rejected ----

TEST(CurveProperties, StraightCurvesHaveNoFrenetFrame) {
  Scene s(R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [1, 2, 3]}
{"op": "point", "id": "C", "at": [2, 4, 6]}
{"op": "point", "id": "D", "at": [5, 10, 15]}
{"op": "line", "id": "l", "through": ["A", "B"]}
{"op": "bspline", "id": "b", "control": ["A", "B", "C", "D"]}
{"op": "point_on", "id": "P", "object": "l", "near": [0.4, 0.7, 1.1]}
{"op": "point_on", "id": "Q", "object": "b", "t": 0.4}
)");
  for (const char* curve : {"l", "b"}) {
    SCOPED_TRACE(curve);
    const std::string point = curve == std::string("l") ? "P" : "Q";
    for (const char* op : {"frenet_frame", "curvature_center", "curvature_circle",
                           "curvature_plane", "rectifying_plane", "curvature_axis",
                           "meusnier_point", "osculating_sphere", "torsion", "curvature_radius"}) {
      const std::string id = std::string(op) + "_" + curve;
      s.c.apply(json{{"op", op}, {"id", id}, {"curve", curve}, {"point", point}});
      EXPECT_FALSE(s.defined(id)) << op;
      EXPECT_TRUE(contains_any(s.reason(id), {"straight", "curvature"})) << op << ": " << s.reason(id);
    }
    // The curvature itself is defined: 0; the normal plane too.
    const std::string k = std::string("k_") + curve, np = std::string("np_") + curve;
    s.c.apply(json{{"op", "curvature"}, {"id", k}, {"curve", curve}, {"point", point}});
    s.c.apply(json{{"op", "normal_plane"}, {"id", np}, {"curve", curve}, {"point", point}});
    EXPECT_EQ(s.value(k), 0.0);
    EXPECT_TRUE(s.defined(np)) << s.reason(np);
  }
  EXPECT_TRUE(contains_any(s.reason("frenet_frame_l"), {"straight"}));
}

TEST(CurveProperties, PlanarCurvesHaveNoMeusnierPoint) {
  for (const CurveCase& cc : all_curves()) {
    if (!cc.planar) continue;
    SCOPED_TRACE(cc.name);
    Scene s(cc.scene);
    const CurvePtr curve = curve_of(s, "c");
    const double t = 0.6 * curve->first_parameter() + 0.4 * curve->last_parameter();
    s.c.apply(json{{"op", "point_on"}, {"id", "gP"}, {"object", "c"}, {"t", t}});
    s.c.apply(json{{"op", "meusnier_point"}, {"id", "gM"}, {"curve", "c"}, {"point", "gP"}});
    s.c.apply(json{{"op", "torsion"}, {"id", "gW"}, {"curve", "c"}, {"point", "gP"}});
    EXPECT_FALSE(s.defined("gM"));
    const std::string why = s.reason("gM");
    EXPECT_TRUE(contains_any(why, {"torsion"})) << why;
    EXPECT_TRUE(contains_any(why, {"planar"})) << why;
    EXPECT_EQ(s.value("gW"), 0.0);
  }
}

TEST(CurveProperties, PointNotOnTheCurveIsRejected) {
  for (const CurveCase& cc : all_curves()) {
    SCOPED_TRACE(cc.name);
    Scene s(cc.scene);
    s.apply(R"({"op": "point", "id": "far", "at": [10.0, -7.0, 12.0]})");
    const std::string before = s.hash();
    const std::size_t size = s.c.size();
    for (const char* op : {"frenet_frame", "curvature", "meusnier_point", "osculating_sphere"}) {
      try {
        s.c.apply(json{{"op", op}, {"curve", "c"}, {"point", "far"}});
        ADD_FAILURE() << op << " accepted a point off the curve";
      } catch (const CommandError& e) {
        EXPECT_NE(std::string(e.what()).find("not on the curve"), std::string::npos) << e.what();
      }
    }
    EXPECT_EQ(s.c.size(), size);
    EXPECT_EQ(s.hash(), before);
  }
}

}  // namespace
}  // namespace c3d::test
