// Every elementary operation of construction.md against closed forms:
// points, lines, planes, conics, spheres, solids, projections (point_on),
// tangents and normals, common tangents, B-splines and NURBS, measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::Scene;
using test::name;
using test::pt;
using test::to_vec;
constexpr double kPi = std::numbers::pi;

std::string vec_text(const Vec3& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()}).dump();
}

/// Distance from q to the line through a along unit d.
double point_line_distance(const Vec3& q, const Vec3& a, const Vec3& d) {
  return (q - a).cross(d).norm();
}

// Orthonormal frame of a tilted plane used by several tests: u, v in the
// plane, n = u x v.
const Vec3 kU = Vec3(1, 2, 2) / 3, kV = Vec3(2, -2, 1) / 3, kN = kU.cross(kV);

// ---------------------------------------------------------------- points

TEST(ElementaryPoint, FreePointIsWhereItWasPut) {
  Scene s(pt("A", {1.25, -2.5, 1e-3}));
  EXPECT_EQ(s.point("A"), Vec3(1.25, -2.5, 1e-3));
  EXPECT_EQ(s.json("A")["kind"], "point");
  EXPECT_EQ(to_vec(s.json("A")["bbox"][0]), Vec3(1.25, -2.5, 1e-3));
  EXPECT_EQ(to_vec(s.json("A")["bbox"][1]), Vec3(1.25, -2.5, 1e-3));
}

TEST(ElementaryPoint, MidpointIsTheAverageOfItsPoints) {
  const Vec3 a(1, -2, 3.5), b(-4, 6, 0.25);
  Scene s(pt("A", a) + pt("B", b) + R"({"op":"midpoint","id":"M","of":["A","B"]})");
  EXPECT_EQ(s.point("M"), Vec3(0.5 * (a + b)));
}

// ---------------------------------------------------------- lines, planes

TEST(ElementaryLine, LineThroughTwoPointsRunsFromAToB) {
  const Vec3 a(1, 2, 3), b(4, -2, 15);
  Scene s(pt("A", a) + pt("B", b) + R"({"op":"line","id":"l","through":["A","B"]})");
  EXPECT_VEC_NEAR(s.vec("l", "direction"), Vec3(3, -4, 12) / 13, 1e-15);
  EXPECT_VEC_NEAR(s.point("l"), a, 1e-15);
  EXPECT_EQ(s.vec("l", "from"), a);
  EXPECT_EQ(s.vec("l", "to"), b);
  EXPECT_NEAR(s.vec("l", "direction").norm(), 1.0, 1e-15);
}

TEST(ElementaryLine, PlaneThroughThreePointsHasNormalAlongTheCrossProduct) {
  const Vec3 a(1, 0, 0), b(0, 2, 0), c(0, 0, 3);
  Scene s(pt("A", a) + pt("B", b) + pt("C", c) +
          R"({"op":"plane","id":"p","through":["A","B","C"]})" "\n"
          R"({"op":"plane","id":"q","through":["A","C","B"]})");
  const Vec3 n = (b - a).cross(c - a).normalized();  // (6,3,2)/7
  EXPECT_VEC_NEAR(s.vec("p", "normal"), Vec3(6, 3, 2) / 7, 1e-15);
  EXPECT_VEC_NEAR(s.vec("p", "normal"), n, 1e-15);
  EXPECT_VEC_NEAR(s.vec("q", "normal"), -n, 1e-15);  // the order of the points orients it
  for (const Vec3& x : {a, b, c}) EXPECT_NEAR((x - s.point("p")).dot(n), 0.0, 1e-15);
}

TEST(ElementaryLine, PlaneThroughCollinearPointsIsUndefined) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 1, 1}) + pt("C", {3, 3, 3}) +
          R"({"op":"plane","id":"p","through":["A","B","C"]})");
  EXPECT_FALSE(s.defined("p"));
  EXPECT_NE(s.reason("p").find("collinear"), std::string::npos) << s.reason("p");
}

TEST(ElementaryLine, SymmetryPlaneIsThePerpendicularBisector) {
  const Vec3 a(1, 2, -1), b(3, -2, 3);
  Scene s(pt("A", a) + pt("B", b) + R"({"op":"symmetry_plane","id":"p","of":["A","B"]})" "\n"
          R"({"op":"distance","id":"da","of":["A","p"]})" "\n"
          R"({"op":"distance","id":"db","of":["B","p"]})");
  EXPECT_VEC_NEAR(s.point("p"), Vec3(2, 0, 1), 1e-15);
  EXPECT_VEC_NEAR(s.vec("p", "normal"), Vec3(1, -2, 2) / 3, 1e-15);
  EXPECT_NEAR(s.value("da"), 3.0, 1e-14);
  EXPECT_NEAR(s.value("db"), 3.0, 1e-14);
}

TEST(ElementaryLine, AngleBisectorRunsAlongTheSumOfUnitDirections) {
  const Vec3 o(1, 1, 1);
  const Vec3 d1 = kU, d2 = kV;  // perpendicular, tilted
  Scene s(pt("O", o) + pt("P", o + 2 * d1) + pt("Q", o + 5 * d2) +
          R"({"op":"line","id":"l1","through":["O","P"]})" "\n"
          R"({"op":"line","id":"l2","through":["O","Q"]})" "\n"
          R"({"op":"angle_bisector","id":"b","lines":["l1","l2"]})" "\n"
          R"({"op":"angle","id":"a1","of":["b","l1"]})" "\n"
          R"({"op":"angle","id":"a2","of":["b","l2"]})");
  EXPECT_VEC_NEAR(s.vec("b", "direction"), (d1 + d2).normalized(), 1e-14);
  EXPECT_VEC_NEAR(s.point("b"), o, 1e-12);
  EXPECT_NEAR(s.value("a1"), 45.0, 1e-12);
  EXPECT_NEAR(s.value("a2"), 45.0, 1e-12);
}

TEST(ElementaryLine, AngleBisectorOfAnObtuseAngleAndOfLinesMeetingAwayFromTheirPoints) {
  // l1 along x through the origin; l2 from (3,-1,0) towards (2,1,0), at an obtuse
  // angle to l1, meeting it at (2.5, 0, 0), away from all four points.
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}) + pt("C", {3, -1, 0}) + pt("D", {2, 1, 0}) +
          R"({"op":"line","id":"l1","through":["A","B"]})" "\n"
          R"({"op":"line","id":"l2","through":["C","D"]})" "\n"
          R"({"op":"angle_bisector","id":"b","lines":["l1","l2"]})");
  const Vec3 d1(1, 0, 0), d2 = Vec3(-1, 2, 0).normalized();
  // l2: (3,-1,0) + t(-1,2,0) meets y = 0 at t = 1/2: (2.5, 0, 0).
  EXPECT_VEC_NEAR(s.point("b"), Vec3(2.5, 0, 0), 1e-12);
  EXPECT_VEC_NEAR(s.vec("b", "direction"), (d1 + d2).normalized(), 1e-14);
}

TEST(ElementaryLine, AngleBisectorOfSkewOrParallelLinesIsUndefined) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}) + pt("C", {0, 0, 1}) + pt("D", {0, 1, 1}) +
          pt("E", {0, 1, 0}) + pt("F", {2, 1, 0}) +
          R"({"op":"line","id":"l1","through":["A","B"]})" "\n"
          R"({"op":"line","id":"skew","through":["C","D"]})" "\n"
          R"({"op":"line","id":"par","through":["E","F"]})" "\n"
          R"({"op":"angle_bisector","id":"b1","lines":["l1","skew"]})" "\n"
          R"({"op":"angle_bisector","id":"b2","lines":["l1","par"]})");
  EXPECT_FALSE(s.defined("b1"));
  EXPECT_NE(s.reason("b1").find("skew"), std::string::npos) << s.reason("b1");
  EXPECT_FALSE(s.defined("b2"));
  EXPECT_NE(s.reason("b2").find("parallel"), std::string::npos) << s.reason("b2");
}

TEST(ElementaryLine, PlaneNormalToLineAndLineNormalToPlane) {
  const Vec3 a(1, 2, 3), b(3, 3, 5), p(-1, 4, 0.5);
  Scene s(pt("A", a) + pt("B", b) + pt("P", p) + pt("X", {0, 0, 1}) + pt("Y", {2, 0, 1}) +
          pt("Z", {0, 3, 4}) +
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"plane_normal_to_line","id":"e","line":"l","point":"P"})" "\n"
          R"({"op":"plane","id":"f","through":["X","Y","Z"]})" "\n"
          R"({"op":"line_normal_to_plane","id":"n","plane":"f","point":"P"})" "\n"
          R"({"op":"angle","id":"ang","of":["n","f"]})");
  EXPECT_VEC_NEAR(s.point("e"), p, 0);
  EXPECT_VEC_NEAR(s.vec("e", "normal"), Vec3(2, 1, 2) / 3, 1e-15);
  EXPECT_VEC_NEAR(s.point("n"), p, 0);
  // (2,0,0) x (0,3,3) = (0,-6,6)
  EXPECT_VEC_NEAR(s.vec("n", "direction"), Vec3(0, -1, 1) / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.value("ang"), 90.0, 1e-12);
  EXPECT_FALSE(s.json("n").contains("from"));  // not a line through two points
}

// ----------------------------------------------------------------- conics

TEST(ElementaryCircle, CircumcircleOfA3DTriangle) {
  const Vec3 a(1, 2, 3), b(4, -1, 2), c(0, 5, -2);
  Scene s(pt("A", a) + pt("B", b) + pt("C", c) +
          R"({"op":"circle","id":"k","through":["A","B","C"]})" "\n"
          R"({"op":"point_on","id":"T0","object":"k","t":0})");
  const Vec3 n = (b - a).cross(c - a);
  Eigen::Matrix3d m;
  m.row(0) = 2 * (b - a).transpose();
  m.row(1) = 2 * (c - a).transpose();
  m.row(2) = n.transpose();
  const Vec3 rhs(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm(), n.dot(a));
  const Vec3 center = m.colPivHouseholderQr().solve(rhs);
  const double r = (a - center).norm();

  EXPECT_VEC_NEAR(s.vec("k", "center"), center, 1e-12);
  EXPECT_NEAR(s.num("k", "radius"), r, 1e-12);
  EXPECT_VEC_NEAR(s.vec("k", "normal"), n.normalized(), 1e-14);
  for (const Vec3& x : {a, b, c}) EXPECT_NEAR((x - s.vec("k", "center")).norm(), r, 1e-12);
  // Parameter 0 is A and the circle runs A -> B -> C counter-clockwise about its normal.
  EXPECT_VEC_NEAR(s.point("T0"), a, 1e-12);
  const Vec3 x = (a - center) / r, y = n.normalized().cross(x);
  auto angle = [&](const Vec3& p) {
    const double t = std::atan2((p - center).dot(y), (p - center).dot(x));
    return t < 0 ? t + 2 * kPi : t;
  };
  EXPECT_GT(angle(b), 0.0);
  EXPECT_LT(angle(b), angle(c));
}

TEST(ElementaryCircle, CircleThroughCollinearPointsIsUndefined) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 2, 3}) + pt("C", {2, 4, 6}) +
          R"({"op":"circle","id":"k","through":["A","B","C"]})");
  EXPECT_FALSE(s.defined("k"));
  EXPECT_NE(s.reason("k").find("collinear"), std::string::npos) << s.reason("k");
}

TEST(ElementaryCircle, CircleByCentrePointAndPlanePointIsOrientedTowardsThePlanePoint) {
  const Vec3 o(1, 1, 1);
  Scene s(pt("O", o) + pt("P", o + 2 * kU) + pt("Q", o + 0.5 * kU + 3 * kV) +
          pt("R", o + 0.5 * kU - 3 * kV) +
          R"({"op":"circle","id":"k","center":"O","point":"P","plane_point":"Q"})" "\n"
          R"({"op":"circle","id":"m","center":"O","point":"P","plane_point":"R"})" "\n"
          R"({"op":"point_on","id":"K0","object":"k","t":0})" "\n"
          R"({"op":"point_on","id":"K90","object":"k","t":1.5707963267948966})" "\n"
          R"({"op":"point_on","id":"M90","object":"m","t":1.5707963267948966})");
  EXPECT_VEC_NEAR(s.vec("k", "center"), o, 0);
  EXPECT_NEAR(s.num("k", "radius"), 2.0, 1e-15);
  EXPECT_VEC_NEAR(s.vec("k", "normal"), kN, 1e-15);
  EXPECT_VEC_NEAR(s.vec("m", "normal"), -kN, 1e-15);
  // It starts at `point` and runs towards the side of `plane_point`.
  EXPECT_VEC_NEAR(s.point("K0"), o + 2 * kU, 1e-15);
  EXPECT_VEC_NEAR(s.point("K90"), o + 2 * kV, 1e-15);
  EXPECT_VEC_NEAR(s.point("M90"), o - 2 * kV, 1e-15);
}

TEST(ElementaryCircle, CircleBBoxIsExact) {
  const Vec3 o(1, -2, 0.5);
  Scene s(pt("O", o) + pt("P", o + 2 * kU) + pt("Q", o + kV) +
          R"({"op":"circle","id":"k","center":"O","point":"P","plane_point":"Q"})");
  // Along axis i a circle of radius r and normal n reaches r sqrt(1 - n_i^2).
  Vec3 h;
  for (int i = 0; i < 3; ++i) h[i] = 2 * std::sqrt(1 - kN[i] * kN[i]);
  const auto box = s.json("k")["bbox"];
  EXPECT_VEC_NEAR(to_vec(box[0]), o - h, 1e-14);
  EXPECT_VEC_NEAR(to_vec(box[1]), o + h, 1e-14);
}

TEST(ElementaryEllipse, EllipseRadiiAxesNormalAndBBox) {
  const Vec3 c(1, -1, 2);
  Scene s(pt("C", c) + pt("M", c + 3 * kU) + pt("N", c + 0.7 * kU + 1.5 * kV) +
          R"({"op":"ellipse","id":"e","center":"C","major":"M","minor":"N"})" "\n"
          R"({"op":"point_on","id":"E90","object":"e","t":1.5707963267948966})");
  EXPECT_VEC_NEAR(s.vec("e", "center"), c, 0);
  EXPECT_NEAR(s.num("e", "major_radius"), 3.0, 1e-15);
  EXPECT_NEAR(s.num("e", "minor_radius"), 1.5, 1e-14);
  EXPECT_VEC_NEAR(s.vec("e", "major_direction"), kU, 1e-15);
  EXPECT_VEC_NEAR(s.vec("e", "normal"), kN, 1e-14);
  // Runs from the major vertex towards the side of the minor point.
  EXPECT_VEC_NEAR(s.point("E90"), c + 1.5 * kV, 1e-14);
  Vec3 h;
  for (int i = 0; i < 3; ++i) h[i] = std::hypot(3 * kU[i], 1.5 * kV[i]);
  EXPECT_VEC_NEAR(to_vec(s.json("e")["bbox"][0]), c - h, 1e-14);
  EXPECT_VEC_NEAR(to_vec(s.json("e")["bbox"][1]), c + h, 1e-14);
}

TEST(ElementaryEllipse, EllipseWithMinorLargerThanMajorIsUndefined) {
  Scene s(pt("C", {0, 0, 0}) + pt("M", {1, 0, 0}) + pt("N", {0, 2, 0}) + pt("L", {5, 0, 0}) +
          R"({"op":"ellipse","id":"e","center":"C","major":"M","minor":"N"})" "\n"
          R"({"op":"ellipse","id":"f","center":"C","major":"M","minor":"L"})");
  EXPECT_FALSE(s.defined("e"));
  EXPECT_NE(s.reason("e").find("larger"), std::string::npos) << s.reason("e");
  EXPECT_FALSE(s.defined("f"));
  EXPECT_NE(s.reason("f").find("major axis"), std::string::npos) << s.reason("f");
}

// ------------------------------------------------------- spheres, solids

TEST(ElementarySphere, SphereByPointAndByRadius) {
  const Vec3 c(1, 2, 3);
  Scene s(pt("C", c) + pt("P", c + Vec3(2, 3, 6)) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})" "\n"
          R"({"op":"sphere","id":"t","center":"C","radius":2.5})");
  EXPECT_VEC_NEAR(s.vec("s", "center"), c, 0);
  EXPECT_NEAR(s.num("s", "radius"), 7.0, 1e-15);
  EXPECT_EQ(s.num("t", "radius"), 2.5);
  EXPECT_VEC_NEAR(to_vec(s.json("s")["bbox"][0]), c - Vec3::Constant(7), 1e-12);
  EXPECT_VEC_NEAR(to_vec(s.json("s")["bbox"][1]), c + Vec3::Constant(7), 1e-12);
  EXPECT_VEC_NEAR(to_vec(s.json("t")["bbox"][0]), c - Vec3::Constant(2.5), 1e-12);
  EXPECT_VEC_NEAR(to_vec(s.json("t")["bbox"][1]), c + Vec3::Constant(2.5), 1e-12);
}

TEST(ElementarySphere, SphereWithCoincidentCentreAndPointIsUndefined) {
  Scene s(pt("C", {1, 1, 1}) + pt("P", {1, 1, 1}) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})");
  EXPECT_FALSE(s.defined("s"));
  EXPECT_NE(s.reason("s").find("radius is zero"), std::string::npos) << s.reason("s");
}

TEST(ElementarySolid, CylinderVolumeAndAreaWithRadiusFromAPoint) {
  const Vec3 a(1, 1, 1), axis(1, 2, 2);  // height 3
  const double r = 0.8, h = 3;
  const Vec3 p = a + 0.5 * axis + r * Vec3(2, -2, 1) / 3;  // r from the axis, off its ends
  Scene s(pt("A", a) + pt("B", a + axis) + pt("P", p) +
          R"({"op":"cylinder","id":"z","axis":["A","B"],"point":"P"})" "\n"
          R"({"op":"cylinder","id":"w","axis":["A","B"],"radius":0.8})" "\n"
          R"({"op":"volume","id":"vz","of":"z"})" "\n"
          R"({"op":"area","id":"az","of":"z"})");
  EXPECT_EQ(s.json("z")["kind"], "solid");
  for (const char* id : {"z", "w"}) {
    EXPECT_NEAR(s.num(id, "volume"), kPi * r * r * h, 1e-9) << id;
    EXPECT_NEAR(s.num(id, "area"), 2 * kPi * r * (r + h), 1e-9) << id;
  }
  EXPECT_NEAR(s.value("vz"), kPi * r * r * h, 1e-9);
  EXPECT_NEAR(s.value("az"), 2 * kPi * r * (r + h), 1e-9);
}

TEST(ElementarySolid, ConeVolumeAndArea) {
  const double r = 1.5, h = 2.5;
  Scene s(pt("B", {1, 0, -1}) + pt("A", {1, 0, -1 + h}) + pt("P", {1 + r, 0, 0.3}) +
          R"({"op":"cone","id":"c","apex":"A","base_center":"B","point":"P"})" "\n"
          R"({"op":"cone","id":"d","apex":"A","base_center":"B","radius":1.5})");
  for (const char* id : {"c", "d"}) {
    EXPECT_NEAR(s.num(id, "volume"), kPi * r * r * h / 3, 1e-9) << id;
    EXPECT_NEAR(s.num(id, "area"), kPi * r * (r + std::sqrt(r * r + h * h)), 1e-9) << id;
  }
  const auto box = s.json("c")["bbox"];
  EXPECT_VEC_NEAR(to_vec(box[0]), Vec3(1 - r, -r, -1), 1e-6);
  EXPECT_VEC_NEAR(to_vec(box[1]), Vec3(1 + r, r, -1 + h), 1e-6);
}

TEST(ElementarySolid, CuboidVolumeAreaAndBBox) {
  Scene s(pt("A", {1, 2, 3}) + pt("B", {-1, 5, 4}) +
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"B"})" "\n"
          R"({"op":"volume","id":"v","of":"b"})" "\n"
          R"({"op":"area","id":"a","of":"b"})");
  EXPECT_NEAR(s.num("b", "volume"), 2 * 3 * 1, 1e-12);
  EXPECT_NEAR(s.num("b", "area"), 2 * (2 * 3 + 2 * 1 + 3 * 1), 1e-12);
  EXPECT_NEAR(s.value("v"), 6, 1e-12);
  EXPECT_NEAR(s.value("a"), 22, 1e-12);
  EXPECT_VEC_NEAR(to_vec(s.json("b")["bbox"][0]), Vec3(-1, 2, 3), 1e-6);
  EXPECT_VEC_NEAR(to_vec(s.json("b")["bbox"][1]), Vec3(1, 5, 4), 1e-6);
}

TEST(ElementarySolid, FlatCuboidAndCylinderOnAxisPointAreUndefined) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 1, 0}) + pt("C", {0, 0, 2}) + pt("D", {0, 0, 1}) +
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"B"})" "\n"
          R"({"op":"cylinder","id":"z","axis":["A","C"],"point":"D"})");
  EXPECT_FALSE(s.defined("b"));
  EXPECT_NE(s.reason("b").find("flat"), std::string::npos) << s.reason("b");
  EXPECT_FALSE(s.defined("z"));
  EXPECT_NE(s.reason("z").find("on the axis"), std::string::npos) << s.reason("z");
}

// ------------------------------------------------- projections (point_on)

TEST(PointOnProjection, OntoALineIsTheFootOfThePerpendicular) {
  const Vec3 a(1, 2, 3), b(4, -2, 15), q(-3, 7, 2);
  Scene s(pt("A", a) + pt("B", b) + R"({"op":"line","id":"l","through":["A","B"]})" "\n" +
          R"({"op":"point_on","id":"P","object":"l","near":)" + vec_text(q) + "}\n" +
          R"({"op":"point_on","id":"F","object":"l","near":[100,100,100]})");
  const Vec3 d = (b - a).normalized();
  EXPECT_VEC_NEAR(s.point("P"), a + (q - a).dot(d) * d, 1e-13);
  // The line is infinite: the foot may lie beyond the two points.
  const Vec3 far(100, 100, 100);
  EXPECT_VEC_NEAR(s.point("F"), a + (far - a).dot(d) * d, 1e-12);
}

TEST(PointOnProjection, OntoAPlaneDropsTheNormalComponent) {
  const Vec3 q(3, -4, 7);
  Scene s(pt("A", {1, 0, 0}) + pt("B", {0, 2, 0}) + pt("C", {0, 0, 3}) +
          R"({"op":"plane","id":"p","through":["A","B","C"]})" "\n" +
          R"({"op":"point_on","id":"P","object":"p","near":)" + vec_text(q) + "}");
  const Vec3 n = Vec3(6, 3, 2) / 7, a(1, 0, 0);
  EXPECT_VEC_NEAR(s.point("P"), q - (q - a).dot(n) * n, 1e-12);
}

TEST(PointOnProjection, OntoACircleIsTheRadialProjectionInItsPlane) {
  const Vec3 o(1, 1, 1), q(4, -1, 3);
  Scene s(pt("O", o) + pt("P", o + 2 * kU) + pt("Q", o + kV) +
          R"({"op":"circle","id":"k","center":"O","point":"P","plane_point":"Q"})" "\n" +
          R"({"op":"point_on","id":"G","object":"k","near":)" + vec_text(q) + "}");
  const Vec3 in_plane = (q - o) - (q - o).dot(kN) * kN;
  EXPECT_VEC_NEAR(s.point("G"), o + 2 * in_plane.normalized(), 1e-12);
}

TEST(PointOnProjection, OntoASphereIsTheRadialProjection) {
  const Vec3 c(1, 2, 3);
  Scene s(pt("C", c) + R"({"op":"sphere","id":"s","center":"C","radius":2})" "\n"
          R"({"op":"point_on","id":"P","object":"s","near":[5,-1,4]})" "\n"
          R"({"op":"point_on","id":"I","object":"s","near":[1.5,2.25,3.1]})");
  for (auto [id, q] : {std::pair{"P", Vec3(5, -1, 4)}, std::pair{"I", Vec3(1.5, 2.25, 3.1)}})
    EXPECT_VEC_NEAR(s.point(id), c + 2 * (q - c).normalized(), 1e-9) << id;
}

TEST(PointOnProjection, OntoAnEllipseIsTheNearestPoint) {
  const Vec3 c(0.5, 0, 1);
  const Vec3 q = c + 1.0 * kU + 2.5 * kV + 0.4 * kN;
  Scene s(pt("C", c) + pt("M", c + 3 * kU) + pt("N", c + 1.5 * kV) +
          R"({"op":"ellipse","id":"e","center":"C","major":"M","minor":"N"})" "\n" +
          R"({"op":"point_on","id":"P","object":"e","near":)" + vec_text(q) + "}");
  const Vec3 p = s.point("P");
  // On the ellipse: ((p-c).u / a)^2 + ((p-c).v / b)^2 = 1, in its plane.
  const Vec3 d = p - c;
  EXPECT_NEAR(std::pow(d.dot(kU) / 3, 2) + std::pow(d.dot(kV) / 1.5, 2), 1.0, 1e-12);
  EXPECT_NEAR(d.dot(kN), 0.0, 1e-14);
  // Nearest: no sampled point of the ellipse is closer.
  double best = 1e300;
  for (int i = 0; i < 100000; ++i) {
    const double t = 2 * kPi * i / 100000;
    best = std::min(best, (c + 3 * std::cos(t) * kU + 1.5 * std::sin(t) * kV - q).norm());
  }
  EXPECT_LE((p - q).norm(), best + 1e-12);
  EXPECT_GE((p - q).norm(), best - 1e-6);
}

TEST(PointOnProjection, OntoABSplineIsTheNearestPoint) {
  Scene s(pt("P0", {0, 0, 0}) + pt("P1", {1, 2, 0}) + pt("P2", {2, -1, 1}) +
          pt("P3", {3, 1, 2}) + pt("P4", {4, 0, 0}) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3","P4"]})" "\n"
          R"({"op":"point_on","id":"G","object":"c","near":[2.2,1.5,-0.5]})");
  const Vec3 q(2.2, 1.5, -0.5), p = s.point("G");
  const CurvePtr curve = as_curve(s.value_of("c"));
  ASSERT_TRUE(curve);
  double best = 1e300;
  const double t0 = curve->first_parameter(), t1 = curve->last_parameter();
  for (int i = 0; i <= 20000; ++i)
    best = std::min(best, (curve->point(t0 + (t1 - t0) * i / 20000) - q).norm());
  EXPECT_LE((p - q).norm(), best + 1e-12);
  EXPECT_GE((p - q).norm(), best - 1e-6);
  // Interior nearest point: q - p is normal to the curve.
  const double t = curve->nearest_parameter(p);
  EXPECT_LT((curve->point(t) - p).norm(), 1e-12);
  EXPECT_NEAR((q - p).dot(curve->jet(t).d1.normalized()), 0.0, 1e-9);
}

TEST(PointOnProjection, OntoANurbsSurfaceIsTheNearestPoint) {
  std::string scene;
  std::string rows = "[";
  for (int i = 0; i < 4; ++i) {
    rows += i ? ",[" : "[";
    for (int j = 0; j < 4; ++j) {
      const std::string id = name("S", i, "", j);
      scene += pt(id, {double(i), double(j), (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.5 : 0.0});
      rows += (j ? ",\"" : "\"") + id + "\"";
    }
    rows += "]";
  }
  rows += "]";
  scene += R"({"op":"nurbs_surface","id":"f","control":)" + rows + "}\n";
  scene += R"({"op":"point_on","id":"G","object":"f","near":[1.2,1.9,2.5]})";
  Scene s(scene);
  const Vec3 q(1.2, 1.9, 2.5), p = s.point("G");
  const SurfacePtr surf = as_surface(s.value_of("f"));
  ASSERT_TRUE(surf);
  const ParameterBounds b = surf->bounds();
  double best = 1e300;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j)
      best = std::min(best, (surf->point(b.u0 + (b.u1 - b.u0) * i / 400,
                                         b.v0 + (b.v1 - b.v0) * j / 400) - q).norm());
  EXPECT_LE((p - q).norm(), best + 1e-12);
  EXPECT_GE((p - q).norm(), best - 1e-4);
  const Vec2 uv = surf->nearest_uv(p);
  const SurfaceJet jet = surf->jet(uv.x(), uv.y());
  EXPECT_LT((jet.p - p).norm(), 1e-12);
  EXPECT_NEAR((q - p).dot(jet.du.normalized()), 0.0, 1e-8);
  EXPECT_NEAR((q - p).dot(jet.dv.normalized()), 0.0, 1e-8);
}

TEST(PointOnProjection, OntoASolidIsTheNearestBoundaryPoint) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 2, 3}) +
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"B"})" "\n"
          R"({"op":"point_on","id":"F","object":"b","near":[2,1,1.5]})" "\n"
          R"({"op":"point_on","id":"E","object":"b","near":[2,3,1.5]})" "\n"
          R"({"op":"point_on","id":"V","object":"b","near":[-1,-1,-1]})" "\n"
          R"({"op":"point_on","id":"I","object":"b","near":[0.5,1.2,2.9]})" "\n" +
          pt("Z0", {0, 0, 0}) + pt("Z1", {0, 0, 2}) +
          R"({"op":"cylinder","id":"z","axis":["Z0","Z1"],"radius":1})" "\n"
          R"({"op":"point_on","id":"L","object":"z","near":[3,4,1.25]})" "\n"
          R"({"op":"point_on","id":"T","object":"z","near":[0.2,0.1,5]})");
  // Outside the box the nearest point clamps the coordinates to the box.
  EXPECT_VEC_NEAR(s.point("F"), Vec3(1, 1, 1.5), 1e-9);   // face
  EXPECT_VEC_NEAR(s.point("E"), Vec3(1, 2, 1.5), 1e-9);   // edge
  EXPECT_VEC_NEAR(s.point("V"), Vec3(0, 0, 0), 1e-9);     // vertex
  EXPECT_VEC_NEAR(s.point("I"), Vec3(0.5, 1.2, 3), 1e-9); // inside: the nearest face z = 3
  EXPECT_VEC_NEAR(s.point("L"), Vec3(0.6, 0.8, 1.25), 1e-9);  // lateral face
  EXPECT_VEC_NEAR(s.point("T"), Vec3(0.2, 0.1, 2), 1e-9);     // top disc
}

TEST(PointOnProjection, ByParameterOnACurveAndBySurfaceParameters) {
  Scene s(pt("O", {0, 0, 0}) + pt("X", {2, 0, 0}) + pt("Y", {0, 1, 0}) +
          R"({"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"})" "\n"
          R"({"op":"point_on","id":"P","object":"k","t":0.5235987755982988})" "\n"
          R"({"op":"point_on","id":"W","object":"k","t":6.806784082777885})" "\n"
          R"({"op":"sphere","id":"s","center":"O","radius":3})" "\n"
          R"({"op":"point_on","id":"U","object":"s","uv":[0,0]})");
  EXPECT_VEC_NEAR(s.point("P"), Vec3(std::sqrt(3.0), 1, 0), 1e-15);
  EXPECT_VEC_NEAR(s.point("W"), Vec3(std::sqrt(3.0), 1, 0), 1e-14);  // 2 pi + pi/6 wraps
  EXPECT_NEAR(s.point("U").norm(), 3.0, 1e-15);
}

// --------------------------------------------------- tangents, normals

TEST(ElementaryTangent, TangentOfACircleRunsCounterClockwiseAlongIt) {
  const Vec3 o(1, 1, 1);
  Scene s(pt("O", o) + pt("P", o + 2 * kU) + pt("Q", o + kV) +
          R"({"op":"circle","id":"k","center":"O","point":"P","plane_point":"Q"})" "\n"
          R"({"op":"point_on","id":"G","object":"k","near":[4,-1,3]})" "\n"
          R"({"op":"tangent","id":"t","curve":"k","point":"G"})" "\n"
          R"({"op":"tangent","id":"t0","curve":"k","point":"P"})");
  const Vec3 g = s.point("G");
  EXPECT_VEC_NEAR(s.point("t"), g, 0);
  EXPECT_VEC_NEAR(s.vec("t", "direction"), kN.cross((g - o) / 2), 1e-12);
  EXPECT_VEC_NEAR(s.vec("t0", "direction"), kV, 1e-14);
}

TEST(ElementaryTangent, TangentOfABSplineFollowsItsDerivative) {
  Scene s(pt("P0", {0, 0, 0}) + pt("P1", {1, 2, 0}) + pt("P2", {2, -1, 1}) +
          pt("P3", {3, 1, 2}) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3"]})" "\n"
          R"({"op":"point_on","id":"G","object":"c","t":0.3})" "\n"
          R"({"op":"tangent","id":"t","curve":"c","point":"G"})" "\n"
          R"({"op":"tangent","id":"t0","curve":"c","point":"P0"})");
  // Cubic Bezier: x'(t) = 3[(1-t)^2 (P1-P0) + 2t(1-t)(P2-P1) + t^2 (P3-P2)].
  const double t = 0.3;
  const Vec3 d = 3 * ((1 - t) * (1 - t) * Vec3(1, 2, 0) + 2 * t * (1 - t) * Vec3(1, -3, 1) +
                      t * t * Vec3(1, 2, 1));
  EXPECT_VEC_NEAR(s.vec("t", "direction"), d.normalized(), 1e-12);
  EXPECT_VEC_NEAR(s.vec("t0", "direction"), Vec3(1, 2, 0).normalized(), 1e-12);
}

TEST(ElementaryTangent, SurfaceNormalAndTangentPlaneOfASphereAreRadial) {
  const Vec3 c(1, 2, 3);
  Scene s(pt("C", c) + R"({"op":"sphere","id":"s","center":"C","radius":2})" "\n"
          R"({"op":"point_on","id":"P","object":"s","near":[3,5,1]})" "\n"
          R"({"op":"surface_normal","id":"n","surface":"s","point":"P"})" "\n"
          R"({"op":"tangent_plane","id":"e","surface":"s","point":"P"})" "\n"
          R"({"op":"distance","id":"d","of":["C","e"]})");
  const Vec3 p = s.point("P");
  const Vec3 radial = (p - c) / 2;
  EXPECT_VEC_NEAR(s.point("n"), p, 0);
  EXPECT_VEC_NEAR(s.vec("n", "direction"), radial, 1e-9);  // outward
  EXPECT_VEC_NEAR(s.point("e"), p, 0);
  EXPECT_VEC_NEAR(s.vec("e", "normal"), radial, 1e-9);
  EXPECT_NEAR(s.value("d"), 2.0, 1e-9);
}

TEST(ElementaryTangent, TangentAtAPointOffTheCurveIsRejected) {
  Scene s(pt("O", {0, 0, 0}) + pt("X", {2, 0, 0}) + pt("Y", {0, 1, 0}) + pt("F", {0, 0, 1}) +
          R"({"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"})");
  const std::string before = s.hash();
  try {
    s.apply(R"({"op":"tangent","id":"t","curve":"k","point":"F"})");
    FAIL() << "accepted a tangent at a point off the curve";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("is not on the curve"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.hash(), before);
  EXPECT_FALSE(s.c.find("t"));
}

// ---------------------------------------------------- common tangents

struct TwoCircles {
  Vec3 c1, c2;
  double r1, r2;
  std::string scene(const std::string& extra) const {
    // Both circles lie in the tilted plane spanned by kU, kV.
    return pt("C1", c1) + pt("R1", c1 + r1 * kU) + pt("C2", c2) + pt("R2", c2 + r2 * kU) +
           pt("Q1", c1 + kV) + pt("Q2", c2 + kV) +
           R"({"op":"circle","id":"k1","center":"C1","point":"R1","plane_point":"Q1"})" "\n"
           R"({"op":"circle","id":"k2","center":"C2","point":"R2","plane_point":"Q2"})" "\n" +
           extra;
  }
};

std::string tangents() {
  std::string out;
  for (int i = 0; i < 4; ++i)
    out += R"({"op":"common_tangent","id":"t)" + std::to_string(i) +
           R"(","circles":["k1","k2"],"index":)" + std::to_string(i) + "}\n";
  return out;
}

TEST(ElementaryCommonTangent, AllFourTangentsOfSeparateCirclesTouchBoth) {
  const TwoCircles tc{Vec3(1, 1, 1), Vec3(1, 1, 1) + 5 * (0.6 * kU + 0.8 * kV), 1.0, 2.0};
  Scene s(tc.scene(tangents()));
  std::vector<std::pair<Vec3, Vec3>> lines;
  for (int i = 0; i < 4; ++i) {
    const std::string id = name("t", i);
    ASSERT_TRUE(s.defined(id)) << s.reason(id);
    const Vec3 p = s.point(id), d = s.vec(id, "direction");
    EXPECT_NEAR(d.norm(), 1.0, 1e-14);
    EXPECT_NEAR(d.dot(kN), 0.0, 1e-14) << id;            // in the circles' plane
    EXPECT_NEAR((p - tc.c1).dot(kN), 0.0, 1e-14) << id;
    EXPECT_NEAR(point_line_distance(tc.c1, p, d), tc.r1, 1e-12) << id;
    EXPECT_NEAR(point_line_distance(tc.c2, p, d), tc.r2, 1e-12) << id;
    // Outer tangents (0, 1) leave both centres on one side, inner ones (2, 3) between.
    const Vec3 side = kN.cross(d);
    const double s1 = (tc.c1 - p).dot(side), s2 = (tc.c2 - p).dot(side);
    if (i < 2) EXPECT_GT(s1 * s2, 0) << id;
    else EXPECT_LT(s1 * s2, 0) << id;
    lines.push_back({p, d});
  }
  // Four different lines.
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const bool same_dir = lines[i].second.cross(lines[j].second).norm() < 1e-9;
      const bool same_line =
          same_dir && point_line_distance(lines[j].first, lines[i].first, lines[i].second) < 1e-9;
      EXPECT_FALSE(same_line) << "t" << i << " and t" << j << " coincide";
    }
}

TEST(ElementaryCommonTangent, NestedCirclesHaveNoCommonTangent) {
  const TwoCircles tc{Vec3(0, 0, 0), 0.5 * kU, 3.0, 1.0};
  Scene s(tc.scene(tangents()));
  for (int i = 0; i < 4; ++i) {
    const std::string id = name("t", i);
    EXPECT_FALSE(s.defined(id)) << id;
    EXPECT_EQ(s.json(id)["kind"], "line");
    EXPECT_FALSE(s.reason(id).empty());
  }
  EXPECT_NE(s.reason("t0").find("inside"), std::string::npos) << s.reason("t0");
  EXPECT_NE(s.reason("t1").find("inside"), std::string::npos) << s.reason("t1");
}

TEST(ElementaryCommonTangent, OverlappingCirclesHaveOnlyOuterTangents) {
  const TwoCircles tc{Vec3(0, 0, 0), 2.0 * kV, 1.5, 1.0};
  Scene s(tc.scene(tangents()));
  for (const char* id : {"t0", "t1"}) {
    ASSERT_TRUE(s.defined(id)) << s.reason(id);
    EXPECT_NEAR(point_line_distance(tc.c1, s.point(id), s.vec(id, "direction")), 1.5, 1e-12);
    EXPECT_NEAR(point_line_distance(tc.c2, s.point(id), s.vec(id, "direction")), 1.0, 1e-12);
  }
  for (const char* id : {"t2", "t3"}) {
    EXPECT_FALSE(s.defined(id)) << id;
    EXPECT_NE(s.reason(id).find("overlap"), std::string::npos) << s.reason(id);
  }
}

TEST(ElementaryCommonTangent, ConcentricOrNonCoplanarCirclesHaveNoCommonTangent) {
  Scene s(pt("O", {0, 0, 0}) + pt("X1", {1, 0, 0}) + pt("X2", {2, 0, 0}) + pt("Y", {0, 1, 0}) +
          pt("Z", {5, 0, 1}) + pt("Z1", {6, 0, 1}) + pt("Z2", {5, 0, 2}) +
          R"({"op":"circle","id":"k1","center":"O","point":"X1","plane_point":"Y"})" "\n"
          R"({"op":"circle","id":"k2","center":"O","point":"X2","plane_point":"Y"})" "\n"
          R"({"op":"circle","id":"k3","center":"Z","point":"Z1","plane_point":"Z2"})" "\n"
          R"({"op":"common_tangent","id":"c","circles":["k1","k2"],"index":0})" "\n"
          R"({"op":"common_tangent","id":"n","circles":["k1","k3"],"index":0})");
  EXPECT_FALSE(s.defined("c"));
  EXPECT_NE(s.reason("c").find("concentric"), std::string::npos) << s.reason("c");
  EXPECT_FALSE(s.defined("n"));
  EXPECT_NE(s.reason("n").find("coplanar"), std::string::npos) << s.reason("n");
}

// ------------------------------------------------ curves and surfaces

TEST(ElementaryBSpline, EndpointsAreTheFirstAndLastControlPoints) {
  Scene s(pt("P0", {0, 0, 0}) + pt("P1", {1, 2, 0}) + pt("P2", {2, -1, 1}) +
          pt("P3", {3, 1, 2}) + pt("P4", {4, 0, -1}) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3","P4"]})" "\n"
          R"({"op":"bspline","id":"q","control":["P0","P1","P2","P3","P4"],"degree":2})");
  for (const char* id : {"c", "q"}) {
    EXPECT_EQ(s.json(id)["kind"], "curve");
    EXPECT_VEC_NEAR(s.vec(id, "start"), Vec3(0, 0, 0), 1e-14) << id;
    EXPECT_VEC_NEAR(s.vec(id, "end"), Vec3(4, 0, -1), 1e-14) << id;
    EXPECT_FALSE(s.json(id)["closed"].get<bool>());
    EXPECT_GT(s.num(id, "length"), Vec3(4, 0, -1).norm());
  }
}

TEST(ElementaryBSpline, StraightBSplineHasTheLengthOfItsSegment) {
  const Vec3 a(1, -1, 2), d = Vec3(2, 3, 6) / 7;
  // Unevenly spaced but monotone control points on one segment.
  Scene s(pt("P0", a) + pt("P1", a + 0.3 * d) + pt("P2", a + 2.5 * d) + pt("P3", a + 3 * d) +
          pt("P4", a + 7 * d) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3","P4"]})" "\n"
          R"({"op":"length","id":"len","of":"c"})");
  EXPECT_NEAR(s.num("c", "length"), 7.0, 1e-9);
  EXPECT_NEAR(s.value("len"), 7.0, 1e-9);
  EXPECT_VEC_NEAR(s.vec("c", "end"), a + 7 * d, 1e-14);
}

TEST(ElementaryBSpline, DegreeOneBSplineIsItsControlPolygon) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 1, 2}};
  Scene s(pt("P0", p[0]) + pt("P1", p[1]) + pt("P2", p[2]) + pt("P3", p[3]) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3"],"degree":1})" "\n"
          R"({"op":"bspline","id":"two","control":["P0","P1"]})");
  double polygon = 0;
  for (int i = 0; i + 1 < 4; ++i) polygon += (p[i + 1] - p[i]).norm();
  EXPECT_NEAR(s.num("c", "length"), polygon, 1e-9);
  // Two control points: the default degree 3 is lowered to 1.
  ASSERT_TRUE(s.defined("two"));
  EXPECT_NEAR(s.num("two", "length"), p[1].norm(), 1e-12);
}

TEST(ElementaryInterpolate, InterpolatedCurvePassesThroughItsPoints) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0.5}, {2, 1.5, 1}, {3, -1, 0}, {4, 0, 2}, {6, 1, 1}};
  std::string scene, ids;
  for (std::size_t i = 0; i < p.size(); ++i) {
    scene += pt(name("P", i), p[i]);
    ids += (i ? ",\"P" : "\"P") + std::to_string(i) + "\"";
  }
  scene += R"({"op":"interpolate","id":"c","through":[)" + ids + "]}\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    scene += R"({"op":"distance","id":"d)" + std::to_string(i) + R"(","of":["P)" +
             std::to_string(i) + R"(","c"]})" "\n";
  Scene s(scene);
  EXPECT_VEC_NEAR(s.vec("c", "start"), p.front(), 1e-12);
  EXPECT_VEC_NEAR(s.vec("c", "end"), p.back(), 1e-12);
  const CurvePtr curve = as_curve(s.value_of("c"));
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(s.value(name("d", i)), 1e-9) << i;
    EXPECT_LT((curve->point(curve->nearest_parameter(p[i])) - p[i]).norm(), 1e-9) << i;
  }
}

TEST(ElementaryInterpolate, CoincidentConsecutivePointsAreUndefined) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 1, 0}) + pt("C", {1, 1, 0}) +
          R"({"op":"interpolate","id":"c","through":["A","B","C"]})");
  EXPECT_FALSE(s.defined("c"));
  EXPECT_NE(s.reason("c").find("coincide"), std::string::npos) << s.reason("c");
}

/// Control net of a quarter cylinder x^2 + y^2 = 1, 0 <= z <= 1: rows along u
/// are the rational quadratic quarter circle (1,0) (1,1) (0,1).
std::string quarter_cylinder(const std::string& id, const std::string& weights) {
  std::string s;
  const Vec3 arc[3] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      s += pt(id + name("_", i, "", j), arc[i] + Vec3(0, 0, j));
  auto n = [&](int i, int j) { return "\"" + id + name("_", i, "", j) + "\""; };
  s += R"({"op":"nurbs_surface","id":")" + id + R"(","degree_u":2,"degree_v":1,"control":[[)" +
       n(0, 0) + "," + n(0, 1) + "],[" + n(1, 0) + "," + n(1, 1) + "],[" + n(2, 0) + "," +
       n(2, 1) + "]]" + (weights.empty() ? "" : R"(,"weights":)" + weights) + "}\n";
  return s;
}

TEST(ElementaryNurbs, RationalQuarterCircleNetGivesAQuarterCylinder) {
  const std::string w = "[[1,1],[0.7071067811865476,0.7071067811865476],[1,1]]";
  Scene s(quarter_cylinder("f", w) + R"({"op":"point_on","id":"M","object":"f","uv":[0.5,0.5]})" "\n"
          R"({"op":"point_on","id":"G","object":"f","near":[2,2,0.25]})" "\n"
          R"({"op":"area","id":"a","of":"f"})");
  const SurfacePtr surf = as_surface(s.value_of("f"));
  const ParameterBounds b = surf->bounds();
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 4; ++j) {
      const Vec3 x = surf->point(b.u0 + (b.u1 - b.u0) * i / 10, b.v0 + (b.v1 - b.v0) * j / 4);
      EXPECT_NEAR(std::hypot(x.x(), x.y()), 1.0, 1e-14) << i << "," << j;
    }
  const double h = std::sqrt(0.5);
  EXPECT_VEC_NEAR(s.point("M"), Vec3(h, h, 0.5), 1e-14);
  EXPECT_VEC_NEAR(s.point("G"), Vec3(h, h, 0.25), 1e-9);
  EXPECT_NEAR(s.value("a"), kPi / 2, 1e-8);
  EXPECT_NEAR(s.num("f", "area"), kPi / 2, 1e-8);
}

TEST(ElementaryNurbs, WeightsChangeTheSurfaceAndUnitWeightsDoNot) {
  Scene s(quarter_cylinder("r", "[[1,1],[0.7071067811865476,0.7071067811865476],[1,1]]") +
          quarter_cylinder("p", "") + quarter_cylinder("u", "[[1,1],[1,1],[1,1]]") +
          R"({"op":"point_on","id":"Mr","object":"r","uv":[0.5,0.5]})" "\n"
          R"({"op":"point_on","id":"Mp","object":"p","uv":[0.5,0.5]})" "\n"
          R"({"op":"point_on","id":"Mu","object":"u","uv":[0.5,0.5]})");
  // Polynomial quadratic Bezier at 1/2: (P0 + 2 P1 + P2) / 4 = (3/4, 3/4).
  EXPECT_VEC_NEAR(s.point("Mp"), Vec3(0.75, 0.75, 0.5), 1e-14);
  EXPECT_VEC_NEAR(s.point("Mu"), Vec3(0.75, 0.75, 0.5), 1e-14);
  EXPECT_GT((s.point("Mr") - s.point("Mp")).norm(), 0.03);
}

TEST(ElementaryNurbs, WeightsOfTheWrongShapeAreRejected) {
  Scene s;
  EXPECT_THROW(test::run_scene(s.c, quarter_cylinder("f", "[[1,1],[1,1]]")), LineError);
  EXPECT_FALSE(s.c.find("f"));
}

TEST(ElementaryNurbs, EightByEightNetWorks) {
  std::string scene, rows = "[";
  for (int i = 0; i < 8; ++i) {
    rows += i ? ",[" : "[";
    for (int j = 0; j < 8; ++j) {
      const std::string id = name("N", i, "_", j);
      scene += pt(id, {0.5 * i, 0.4 * j, 0.3 * std::sin(i) * std::cos(j)});
      rows += (j ? ",\"" : "\"") + id + "\"";
    }
    rows += "]";
  }
  rows += "]";
  scene += R"({"op":"nurbs_surface","id":"f","control":)" + rows + "}\n";
  scene += R"({"op":"point_on","id":"C00","object":"f","uv":[0,0]})" "\n";
  scene += R"({"op":"point_on","id":"C11","object":"f","uv":[1,1]})" "\n";
  scene += R"({"op":"point_on","id":"C10","object":"f","uv":[1,0]})" "\n";
  Scene s(scene);
  const auto f = s.json("f");  // once: the output computes the area
  ASSERT_TRUE(f["defined"].get<bool>()) << f.dump();
  EXPECT_EQ(f["kind"], "surface");
  // Clamped: the corners of the surface are the corners of the net.
  EXPECT_VEC_NEAR(s.point("C00"), s.point("N0_0"), 1e-14);
  EXPECT_VEC_NEAR(s.point("C11"), s.point("N7_7"), 1e-14);
  EXPECT_VEC_NEAR(s.point("C10"), s.point("N7_0"), 1e-14);
  // The surface lies in the convex hull of its net; clamped, it spans the net's
  // extent in x and y (the box may be padded by OCCT's 1e-7).
  const auto box = f["bbox"];
  EXPECT_NEAR(to_vec(box[0]).x(), 0.0, 1e-6);
  EXPECT_NEAR(to_vec(box[0]).y(), 0.0, 1e-6);
  EXPECT_NEAR(to_vec(box[1]).x(), 3.5, 1e-6);
  EXPECT_NEAR(to_vec(box[1]).y(), 2.8, 1e-6);
  EXPECT_GE(to_vec(box[0]).z(), -0.3 - 1e-6);
  EXPECT_LE(to_vec(box[1]).z(), 0.3 + 1e-6);
  // A non-flat graph over the 3.5 x 2.8 rectangle.
  EXPECT_GT(f["area"].get<double>(), 3.5 * 2.8);
}

TEST(ElementaryInterpolate, InterpolatedSurfacePassesThroughItsGrid) {
  std::string scene, rows = "[";
  std::vector<Vec3> points;
  for (int i = 0; i < 5; ++i) {
    rows += i ? ",[" : "[";
    for (int j = 0; j < 4; ++j) {
      const double x = i, y = 0.8 * j;
      const Vec3 p(x, y, 0.3 * x * x - 0.2 * x * y + 0.1 * y);
      points.push_back(p);
      const std::string id = name("G", i, "_", j);
      scene += pt(id, p);
      rows += (j ? ",\"" : "\"") + id + "\"";
    }
    rows += "]";
  }
  rows += "]";
  scene += R"({"op":"interpolate_surface","id":"f","through":)" + rows + "}\n";
  Scene s(scene);
  const SurfacePtr surf = as_surface(s.value_of("f"));
  ASSERT_TRUE(surf);
  for (const Vec3& p : points) {
    const Vec2 uv = surf->nearest_uv(p);
    EXPECT_LT((surf->point(uv.x(), uv.y()) - p).norm(), 1e-7) << p.transpose();
  }
}

// ------------------------------------------------------------ distance

TEST(Distance, BetweenTwoPoints) {
  Scene s(pt("A", {1, 2, 3}) + pt("B", {4, 6, 15}) +
          R"({"op":"distance","id":"d","of":["A","B"]})");
  EXPECT_NEAR(s.value("d"), 13.0, 1e-14);
  EXPECT_EQ(s.json("d")["kind"], "scalar");
  EXPECT_FALSE(s.json("d").contains("bbox"));
}

TEST(Distance, FromAPointToALine) {
  const Vec3 a(1, 2, 3), b(4, -2, 15), q(-3, 7, 2);
  Scene s(pt("A", a) + pt("B", b) + pt("Q", q) +
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"distance","id":"d","of":["Q","l"]})" "\n"
          R"({"op":"distance","id":"e","of":["l","Q"]})");
  const double expected = (q - a).cross(b - a).norm() / (b - a).norm();
  EXPECT_NEAR(s.value("d"), expected, 1e-13);
  EXPECT_NEAR(s.value("e"), expected, 1e-13);
}

TEST(Distance, BetweenSkewAndParallelLines) {
  const Vec3 a(0, 0, 0), b(1, 1, 0), c(1, 0, 3), d(2, 2, 5);
  Scene s(pt("A", a) + pt("B", b) + pt("C", c) + pt("D", d) + pt("E", {0, 1, 1}) +
          pt("F", {2, 3, 1}) +
          R"({"op":"line","id":"l1","through":["A","B"]})" "\n"
          R"({"op":"line","id":"l2","through":["C","D"]})" "\n"
          R"({"op":"line","id":"l3","through":["E","F"]})" "\n"
          R"({"op":"distance","id":"skew","of":["l1","l2"]})" "\n"
          R"({"op":"distance","id":"par","of":["l1","l3"]})");
  const Vec3 n = (b - a).cross(d - c);
  EXPECT_NEAR(s.value("skew"), std::abs((c - a).dot(n)) / n.norm(), 1e-13);
  // l3 is l1 shifted by (0,1,1): distance |(0,1,1) x (1,1,0)/sqrt2| = sqrt(3/2).
  EXPECT_NEAR(s.value("par"), std::sqrt(1.5), 1e-13);
}

TEST(Distance, FromAPointToAPlane) {
  Scene s(pt("A", {1, 0, 0}) + pt("B", {0, 2, 0}) + pt("C", {0, 0, 3}) + pt("Q", {3, -4, 7}) +
          R"({"op":"plane","id":"p","through":["A","B","C"]})" "\n"
          R"({"op":"distance","id":"d","of":["Q","p"]})");
  // Plane 6x + 3y + 2z = 6: |18 - 12 + 14 - 6| / 7 = 2.
  EXPECT_NEAR(s.value("d"), 2.0, 1e-14);
}

TEST(Distance, FromAPointToASphereOutsideAndInside) {
  Scene s(pt("C", {1, 2, 3}) + pt("Q", {3, 5, 9}) + pt("I", {1.5, 2, 3}) +
          R"({"op":"sphere","id":"s","center":"C","radius":2})" "\n"
          R"({"op":"distance","id":"out","of":["Q","s"]})" "\n"
          R"({"op":"distance","id":"in","of":["s","I"]})");
  EXPECT_NEAR(s.value("out"), 5.0, 1e-14);
  EXPECT_NEAR(s.value("in"), 1.5, 1e-14);
}

TEST(Distance, FromAPointToACircle) {
  const Vec3 o(1, 1, 1), q(4, -1, 3);
  Scene s(pt("O", o) + pt("P", o + 2 * kU) + pt("Q", o + kV) + pt("X", q) + pt("Axis", o + 3 * kN) +
          R"({"op":"circle","id":"k","center":"O","point":"P","plane_point":"Q"})" "\n"
          R"({"op":"distance","id":"d","of":["X","k"]})" "\n"
          R"({"op":"distance","id":"a","of":["Axis","k"]})");
  const Vec3 in_plane = (q - o) - (q - o).dot(kN) * kN;
  EXPECT_NEAR(s.value("d"), (q - (o + 2 * in_plane.normalized())).norm(), 1e-13);
  EXPECT_NEAR(s.value("a"), std::sqrt(13.0), 1e-13);  // on the axis: every point at sqrt(9 + 4)
}

TEST(Distance, BetweenTwoSpheres) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {6, 0, 8}) + pt("C", {0.5, 0, 0}) + pt("D", {1, 0, 0}) +
          R"({"op":"sphere","id":"s1","center":"A","radius":3})" "\n"
          R"({"op":"sphere","id":"s2","center":"B","radius":2})" "\n"
          R"({"op":"sphere","id":"s3","center":"C","radius":1})" "\n"
          R"({"op":"sphere","id":"s4","center":"D","radius":2.5})" "\n"
          R"({"op":"distance","id":"apart","of":["s1","s2"]})" "\n"
          R"({"op":"distance","id":"nested","of":["s1","s3"]})" "\n"
          R"({"op":"distance","id":"cut","of":["s1","s4"]})");
  EXPECT_NEAR(s.value("apart"), 10.0 - 5.0, 1e-14);
  EXPECT_NEAR(s.value("nested"), 3.0 - 1.0 - 0.5, 1e-14);
  EXPECT_NEAR(s.value("cut"), 0.0, 1e-14);
}

TEST(Distance, FromAPointToABoxBySolidGeometry) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 2, 3}) + pt("Q", {4, 6, 3}) +
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"B"})" "\n"
          R"({"op":"distance","id":"d","of":["Q","b"]})");
  EXPECT_NEAR(s.value("d"), 5.0, 1e-7);  // nearest (1, 2, 3)
}

// --------------------------------------------------------------- angle

TEST(Angle, BetweenLinesIsUnorientedInDegrees) {
  Scene s(pt("O", {1, 1, 1}) + pt("X", {2, 1, 1}) + pt("Y", {1.5, 1 + std::sqrt(0.75), 1}) +
          pt("W", {0.5, 1 + std::sqrt(0.75), 1}) + pt("Z", {1, 1, 4}) +
          R"({"op":"line","id":"lx","through":["O","X"]})" "\n"
          R"({"op":"line","id":"ly","through":["O","Y"]})" "\n"
          R"({"op":"line","id":"lw","through":["O","W"]})" "\n"
          R"({"op":"line","id":"lz","through":["O","Z"]})" "\n"
          R"({"op":"angle","id":"a60","of":["lx","ly"]})" "\n"
          R"({"op":"angle","id":"a120","of":["lx","lw"]})" "\n"
          R"({"op":"angle","id":"a90","of":["lz","lx"]})" "\n"
          R"({"op":"angle","id":"a0","of":["lx","lx"]})");
  EXPECT_NEAR(s.value("a60"), 60.0, 1e-12);
  EXPECT_NEAR(s.value("a120"), 60.0, 1e-12);  // lines, not rays
  EXPECT_NEAR(s.value("a90"), 90.0, 1e-12);
  EXPECT_NEAR(s.value("a0"), 0.0, 1e-12);
}

TEST(Angle, BetweenPlanesAndBetweenALineAndAPlane) {
  const double c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
  Scene s(pt("O", {0, 0, 0}) + pt("X", {1, 0, 0}) + pt("Y", {0, 1, 0}) +
          pt("T", {0, c30, s30}) + pt("L", {1, 0, std::sqrt(3.0)}) +
          R"({"op":"plane","id":"ground","through":["O","X","Y"]})" "\n"
          R"({"op":"plane","id":"tilted","through":["O","X","T"]})" "\n"
          R"({"op":"line","id":"l","through":["O","L"]})" "\n"
          R"({"op":"angle","id":"pp","of":["ground","tilted"]})" "\n"
          R"({"op":"angle","id":"lp","of":["l","ground"]})" "\n"
          R"({"op":"angle","id":"pl","of":["ground","l"]})");
  EXPECT_NEAR(s.value("pp"), 30.0, 1e-12);
  EXPECT_NEAR(s.value("lp"), 60.0, 1e-12);  // the line rises at 60 degrees
  EXPECT_NEAR(s.value("pl"), 60.0, 1e-12);
}

// ------------------------------------------------- length, area, volume

TEST(Length, OfASegmentACircleAndAnEllipse) {
  Scene s(pt("A", {1, 2, 3}) + pt("B", {4, 6, 15}) + pt("O", {0, 0, 0}) + pt("X", {3, 0, 0}) +
          pt("Y", {0, 1.5, 0}) + pt("Z", {0, 0, 1}) +
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"})" "\n"
          R"({"op":"ellipse","id":"e","center":"O","major":"X","minor":"Y"})" "\n"
          R"({"op":"length","id":"ll","of":"l"})" "\n"
          R"({"op":"length","id":"lk","of":"k"})" "\n"
          R"({"op":"length","id":"le","of":"e"})");
  EXPECT_NEAR(s.value("ll"), 13.0, 1e-14);
  EXPECT_NEAR(s.value("lk"), 6 * kPi, 1e-13);
  // Ellipse a = 3, b = 1.5: integrate sqrt(a^2 sin^2 + b^2 cos^2) with Simpson's rule.
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * kPi * i / n;
    const double f = std::hypot(3 * std::sin(t), 1.5 * std::cos(t));
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  EXPECT_NEAR(s.value("le"), sum * (2 * kPi / n) / 3, 1e-9);
}

TEST(Length, OfAnInfiniteLineIsUndefined) {
  Scene s(pt("O", {0, 0, 0}) + pt("X", {1, 0, 0}) + pt("Y", {0, 1, 0}) +
          R"({"op":"plane","id":"p","through":["O","X","Y"]})" "\n"
          R"({"op":"line_normal_to_plane","id":"n","plane":"p","point":"O"})" "\n"
          R"({"op":"length","id":"len","of":"n"})");
  EXPECT_FALSE(s.defined("len"));
  EXPECT_NE(s.reason("len").find("infinite"), std::string::npos) << s.reason("len");
}

TEST(AreaVolume, OfASphere) {
  Scene s(pt("C", {1, 2, 3}) + R"({"op":"sphere","id":"s","center":"C","radius":1.5})" "\n"
          R"({"op":"area","id":"a","of":"s"})" "\n"
          R"({"op":"volume","id":"v","of":"s"})");
  EXPECT_NEAR(s.value("a"), 4 * kPi * 2.25, 1e-9);
  EXPECT_NEAR(s.value("v"), 4.0 / 3.0 * kPi * 3.375, 1e-12);
}

TEST(AreaVolume, OfAFlatBilinearPatchIsItsParallelogram) {
  const Vec3 o(1, 0, 2), e1(2, 1, 0), e2(-0.5, 1, 1);
  Scene s(pt("A", o) + pt("B", o + e1) + pt("C", o + e2) + pt("D", o + e1 + e2) +
          R"({"op":"nurbs_surface","id":"f","control":[["A","C"],["B","D"]]})" "\n"
          R"({"op":"area","id":"a","of":"f"})");
  EXPECT_NEAR(s.value("a"), e1.cross(e2).norm(), 1e-10);
}

TEST(AreaVolume, VolumeOfACylinderConeAndBoxAgreeWithTheirSolids) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {0, 0, 2}) + pt("C", {1, 1, 1}) +
          R"({"op":"cylinder","id":"z","axis":["A","B"],"radius":0.5})" "\n"
          R"({"op":"cone","id":"k","apex":"B","base_center":"A","radius":0.5})" "\n"
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"C"})" "\n"
          R"({"op":"volume","id":"vz","of":"z"})" "\n"
          R"({"op":"volume","id":"vk","of":"k"})" "\n"
          R"({"op":"volume","id":"vb","of":"b"})");
  EXPECT_NEAR(s.value("vz"), kPi * 0.25 * 2, 1e-9);
  EXPECT_NEAR(s.value("vk"), kPi * 0.25 * 2 / 3, 1e-9);
  EXPECT_NEAR(s.value("vb"), 1.0, 1e-12);
}

}  // namespace
}  // namespace c3d
