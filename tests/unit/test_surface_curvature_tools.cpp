// Construct3D's surface curvature tools through scenes, against closed forms:
//  * the Dupin indicatrix: every point on k1 x^2 + k2 y^2 = +-1 (times the
//    scale) in the principal frame; an ellipse on the sphere, the cylinder
//    and the outside of a torus, four hyperbola branches inside the torus and
//    on the saddle z = xy, two lines on the torus's top circle and the
//    cylinder; undefined on a plane;
//  * the normal section: its curvature at the point is Euler's
//    |k1 cos^2 t + k2 sin^2 t|, on a sphere, a torus, the NURBS saddle;
//  * the osculating paraboloid: the surface's point, normal and principal
//    curvatures (second-order contact);
//  * the asymptotic directions: normal curvature 0, the axes on z = xy, and
//    undefined at elliptic, parabolic and planar points with the reason;
//  * degenerate input: a point off the surface, a direction off the tangent
//    plane, a scale that is not positive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "c3d/core/dupin_indicatrix_curve.h"
#include "c3d/core/errors.h"
#include "c3d/core/surface_curvature_tools.h"
#include "c3d/core/surface_differential_geometry.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

json at(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

void add_point(Scene& s, const std::string& id, const Vec3& p) {
  s.c.apply(json{{"op", "point"}, {"id", id}, {"at", at(p)}});
}

void glue(Scene& s, const std::string& id, const std::string& surface, const Vec3& near) {
  s.c.apply(json{{"op", "point_on"}, {"id", id}, {"object", surface}, {"near", at(near)}});
}

/// Adds `op` at point `p` of `surface` as object `id` (extra fields merged).
void add_tool(Scene& s, const std::string& op, const std::string& id, const std::string& surface,
              const std::string& p, json extra = json::object()) {
  json cmd{{"op", op}, {"id", id}, {"surface", surface}, {"point", p}};
  cmd.update(extra);
  s.c.apply(cmd);
}

/// The torus of radii R = 3 (tube centre) and r = 1 about the z axis.
constexpr double kR = 3.0, kr = 1.0;
const char* const kTorus = R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 1]}
{"op": "line", "id": "ax", "through": ["A", "B"]}
{"op": "point", "id": "C", "at": [3, 0, 0]}
{"op": "point", "id": "Cp", "at": [4, 0, 0]}
{"op": "point", "id": "Cq", "at": [3, 0, 1]}
{"op": "circle", "id": "k", "center": "C", "point": "Cp", "plane_point": "Cq"}
{"op": "revolve", "id": "torus", "profile": "k", "axis": "ax"}
)";

/// z = x y over [-1, 1]^2 as a biquadratic NURBS patch (control heights are
/// the products of the Bernstein coefficients -1, 0, 1 of x and y).
const char* const kSaddle = R"(
{"op": "point", "id": "S00", "at": [-1, -1, 1]}
{"op": "point", "id": "S01", "at": [-1, 0, 0]}
{"op": "point", "id": "S02", "at": [-1, 1, -1]}
{"op": "point", "id": "S10", "at": [0, -1, 0]}
{"op": "point", "id": "S11", "at": [0, 0, 0]}
{"op": "point", "id": "S12", "at": [0, 1, 0]}
{"op": "point", "id": "S20", "at": [1, -1, -1]}
{"op": "point", "id": "S21", "at": [1, 0, 0]}
{"op": "point", "id": "S22", "at": [1, 1, 1]}
{"op": "nurbs_surface", "id": "s", "control": [["S00", "S01", "S02"], ["S10", "S11", "S12"], ["S20", "S21", "S22"]], "degree_u": 2, "degree_v": 2}
)";

/// The exact jet of `surface` at the point of it nearest to p.
SurfaceJet jet_near(const Scene& s, const std::string& surface, const Vec3& p) {
  const SurfacePtr g = as_surface(s.value_of(surface));
  const Vec2 uv = g->nearest_uv(p);
  return g->jet(uv.x(), uv.y());
}

/// Worst |k1 x^2 + k2 y^2 - sign| over samples of the indicatrix `id`, with
/// (x, y) the coordinates of (p - P) / scale in the principal frame, and the
/// worst distance from the tangent plane; sign +1 for the first half of the
/// branches of a hyperbolic point, -1 for the second, sign(k) elsewhere.
struct ConicCheck {
  double conic = 0, plane = 0;
};
ConicCheck check_conic(const Scene& s, const std::string& id, const PrincipalCurvatures& pc, double scale) {
  const auto& curve = *std::get<CurveValue>(s.value_of(id)).curve;
  const auto* d = dynamic_cast<const DupinIndicatrixCurve*>(&curve);
  EXPECT_NE(d, nullptr) << id;
  ConicCheck out;
  if (!d) return out;
  const int n = d->branch_count();
  for (int b = 0; b < n; ++b)
    for (int k = 0; k <= 20; ++k) {
      const Vec3 q = (d->point(b + k / 20.0 * (1 - 1e-12)) - pc.point) / scale;
      const double x = q.dot(pc.dir1), y = q.dot(pc.dir2);
      double sign = 1;
      if (pc.classification == "hyperbolic") sign = b < 2 ? 1 : -1;
      else sign = (std::abs(pc.k1) >= std::abs(pc.k2) ? pc.k1 : pc.k2) > 0 ? 1 : -1;
      out.conic = std::max(out.conic, std::abs(pc.k1 * x * x + pc.k2 * y * y - sign));
      out.plane = std::max(out.plane, std::abs(q.dot(pc.normal)));
    }
  return out;
}

TEST(DupinIndicatrix, IsACircleOfRadiusScaleTimesRootROnTheSphere) {
  Scene s(R"({"op": "point", "id": "O", "at": [1, 2, 3]}
{"op": "sphere", "id": "S", "center": "O", "radius": 2})");
  glue(s, "P", "S", Vec3(1.5, 2.6, 4.9));
  add_tool(s, "dupin_indicatrix", "d", "S", "P", {{"scale", 0.5}});
  ASSERT_TRUE(s.defined("d")) << s.reason("d");
  const auto j = s.json("d");
  EXPECT_EQ(j["kind"], "curve");
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_NEAR(j["length"].get<double>(), 2 * kPi * 0.5 * std::sqrt(2.0), 1e-12);
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "S", s.point("P")));
  EXPECT_EQ(pc.classification, "umbilic");
  const ConicCheck c = check_conic(s, "d", pc, 0.5);
  EXPECT_LT(c.conic, 1e-13);
  EXPECT_LT(c.plane, 1e-13);
}

TEST(DupinIndicatrix, EllipseOutsideHyperbolasInsideLinesOnTopOfATorus) {
  Scene s(kTorus);
  glue(s, "Po", "torus", Vec3(kR + kr, 0.3, 0));
  glue(s, "Pi", "torus", Vec3(kR - kr, -0.2, 0));
  glue(s, "Pt", "torus", Vec3(kR * std::cos(1.0), kR * std::sin(1.0), kr));
  for (const char* p : {"Po", "Pi", "Pt"}) add_tool(s, "dupin_indicatrix", std::string("d") + p, "torus", p);
  struct Case {
    const char* id;
    const char* point;
    const char* cls;
    int branches;
  };
  for (const Case& c : {Case{"dPo", "Po", "elliptic", 1}, Case{"dPi", "Pi", "hyperbolic", 4},
                        Case{"dPt", "Pt", "parabolic", 2}}) {
    ASSERT_TRUE(s.defined(c.id)) << s.reason(c.id);
    const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "torus", s.point(c.point)));
    EXPECT_EQ(pc.classification, c.cls);
    const auto& curve = *std::get<CurveValue>(s.value_of(c.id)).curve;
    EXPECT_EQ(dynamic_cast<const DupinIndicatrixCurve&>(curve).branch_count(), c.branches) << c.id;
    const ConicCheck k = check_conic(s, c.id, pc, 1.0);
    EXPECT_LT(k.conic, 1e-12) << c.id;
    EXPECT_LT(k.plane, 1e-12) << c.id;
  }
  // Outside: semi-axes sqrt(r) across the tube (along z) and sqrt(R + r)
  // along it.
  const auto bo = s.json("dPo")["bbox"];
  EXPECT_NEAR(bo[1][2].get<double>() - bo[0][2].get<double>(), 2 * std::sqrt(kr), 1e-6);
  // On the top circle the lines run along the circle, sqrt(r) on either side
  // of the point, and k = 0 along them.
  EXPECT_FALSE(s.json("dPt")["closed"].get<bool>());
  const auto& top = dynamic_cast<const DupinIndicatrixCurve&>(*std::get<CurveValue>(s.value_of("dPt")).curve);
  for (int b = 0; b < 2; ++b) {
    const CurveJet j = top.jet(b + 0.5);
    EXPECT_NEAR((j.p - s.point("Pt")).norm(), std::sqrt(kr), 1e-12);
    EXPECT_NEAR(std::abs(j.d1.normalized().dot(Vec3(-std::sin(1.0), std::cos(1.0), 0))), 1.0, 1e-12);
  }
}

TEST(DupinIndicatrix, FollowsItsPointFromEllipticToHyperbolic) {
  Scene s(kTorus);
  glue(s, "P", "torus", Vec3(kR + kr, 0, 0));
  add_tool(s, "dupin_indicatrix", "d", "torus", "P");
  EXPECT_TRUE(s.json("d")["closed"].get<bool>());
  s.apply(R"({"op": "move", "id": "P", "to": [2, 0, 0]})");
  ASSERT_TRUE(s.defined("d")) << s.reason("d");
  EXPECT_FALSE(s.json("d")["closed"].get<bool>());
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "torus", s.point("P")));
  EXPECT_LT(check_conic(s, "d", pc, 1.0).conic, 1e-12);
}

TEST(DupinIndicatrix, HyperbolasOnTheNurbsSaddleHaveTheAsymptoticDirectionsAsAsymptotes) {
  Scene s(kSaddle);
  glue(s, "P", "s", Vec3(0, 0, 0));
  add_tool(s, "dupin_indicatrix", "d", "s", "P", {{"scale", 0.25}});
  ASSERT_TRUE(s.defined("d")) << s.reason("d");
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "s", s.point("P")));
  EXPECT_NEAR(pc.k1, 1.0, 1e-12);
  EXPECT_NEAR(pc.k2, -1.0, 1e-12);
  EXPECT_LT(check_conic(s, "d", pc, 0.25).conic, 1e-12);
  // x^2 - y^2 = +-1 in the frame of (1, +-1)/sqrt 2: the hyperbolas x y = +-1/2
  // of the world, whose asymptotes are the x and y axes.
  const auto& d = dynamic_cast<const DupinIndicatrixCurve&>(*std::get<CurveValue>(s.value_of("d")).curve);
  for (int b = 0; b < 4; ++b)
    for (double t : {0.1, 0.5, 0.9}) {
      const Vec3 q = d.point(b + t) / 0.25;
      EXPECT_NEAR(std::abs(q.x() * q.y()), 0.5, 1e-12);
    }
}

TEST(DupinIndicatrix, UndefinedOnAPlaneAndRejectsABadScaleOrAPointOffTheSurface) {
  Scene s(R"({"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [1, 0, 0]}
{"op": "point", "id": "C", "at": [0, 1, 0]}
{"op": "plane", "id": "pl", "through": ["A", "B", "C"]}
{"op": "point", "id": "Q", "at": [0.2, 0.3, 0]}
{"op": "point", "id": "far", "at": [0.2, 0.3, 0.5]})");
  add_tool(s, "dupin_indicatrix", "d", "pl", "Q");
  EXPECT_FALSE(s.defined("d"));
  EXPECT_NE(s.reason("d").find("planar"), std::string::npos) << s.reason("d");
  EXPECT_THROW(add_tool(s, "dupin_indicatrix", "d2", "pl", "Q", {{"scale", 0}}), CommandError);
  EXPECT_THROW(add_tool(s, "dupin_indicatrix", "d3", "pl", "Q", {{"scale", -1}}), CommandError);
  try {
    add_tool(s, "dupin_indicatrix", "d4", "pl", "far");
    ADD_FAILURE() << "a point off the plane was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not on"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(s.c.find("d4"));
}

TEST(DupinIndicatrix, TwoLinesParallelToTheAxisOfACylinder) {
  Scene s(R"({"op": "point", "id": "A", "at": [0, 0, -2]}
{"op": "point", "id": "B", "at": [0, 0, 2]}
{"op": "cylinder", "id": "cyl", "axis": ["A", "B"], "radius": 4})");
  glue(s, "P", "cyl", Vec3(4 * std::cos(0.7), 4 * std::sin(0.7), 0.5));
  add_tool(s, "dupin_indicatrix", "d", "cyl", "P");
  ASSERT_TRUE(s.defined("d")) << s.reason("d");
  const auto& d = dynamic_cast<const DupinIndicatrixCurve&>(*std::get<CurveValue>(s.value_of("d")).curve);
  ASSERT_EQ(d.branch_count(), 2);
  for (int b = 0; b < 2; ++b) {
    const CurveJet j = d.jet(b + 0.3);
    EXPECT_NEAR(std::abs(j.d1.normalized().z()), 1.0, 1e-12);  // along the axis
    const Vec3 off = j.p - s.point("P");
    EXPECT_NEAR(std::hypot(off.x(), off.y()), 2.0, 1e-9);  // sqrt(R) = 2 across it
  }
}

/// Adds a line `id` through P along cos t dir1 + sin t dir2 of pc.
void add_direction(Scene& s, const std::string& id, const std::string& p, const PrincipalCurvatures& pc,
                   double t) {
  add_point(s, id + "_end", pc.point + std::cos(t) * pc.dir1 + std::sin(t) * pc.dir2);
  s.c.apply(json{{"op", "line"}, {"id", id}, {"through", {p, id + "_end"}}});
}

void expect_euler_on_sections(Scene& s, const std::string& surface, const std::string& p, double tol) {
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, surface, s.point(p)));
  for (int i = 0; i < 6; ++i) {
    const double t = 0.1 + i * kPi / 6;
    const std::string n = std::to_string(i);
    add_direction(s, "dir" + p + n, p, pc, t);
    s.c.apply(json{{"op", "normal_section"}, {"id", "ns" + p + n}, {"surface", surface}, {"point", p},
                   {"direction", "dir" + p + n}});
    s.c.apply(json{{"op", "curvature"}, {"id", "k" + p + n}, {"curve", "ns" + p + n}, {"point", p}});
    ASSERT_TRUE(s.defined("k" + p + n)) << s.reason("ns" + p + n) << s.reason("k" + p + n);
    const double euler = pc.k1 * std::cos(t) * std::cos(t) + pc.k2 * std::sin(t) * std::sin(t);
    EXPECT_NEAR(s.value("k" + p + n), std::abs(euler), tol) << surface << " t=" << t;
    EXPECT_EQ(s.json("ns" + p + n)["kind"], "curve");
  }
}

TEST(NormalSection, CurvatureIsEulersNormalCurvatureOnASphere) {
  Scene s(R"({"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "sphere", "id": "S", "center": "O", "radius": 2.5})");
  glue(s, "P", "S", Vec3(1, 1, 2));
  expect_euler_on_sections(s, "S", "P", 1e-12);
}

TEST(NormalSection, CurvatureIsEulersNormalCurvatureOnATorus) {
  Scene s(kTorus);
  glue(s, "Po", "torus", Vec3(kR + kr, 0.3, 0.2));
  // Inside, where OpenCASCADE's section parts can all be refined (elsewhere
  // some are not: see NormalSection.UndefinedWhereNoPartThroughThePointCanBeRefined).
  glue(s, "Pi", "torus", Vec3(-1.4, -1.4, -0.5));
  expect_euler_on_sections(s, "torus", "Po", 1e-8);
  expect_euler_on_sections(s, "torus", "Pi", 1e-8);
}

TEST(NormalSection, CurvatureIsEulersNormalCurvatureOnTheNurbsSaddle) {
  Scene s(kSaddle);
  glue(s, "P", "s", Vec3(0.2, -0.3, -0.06));
  expect_euler_on_sections(s, "s", "P", 1e-8);
}

TEST(NormalSection, PassesThroughThePointInItsPlane) {
  Scene s(kTorus);
  glue(s, "P", "torus", Vec3(kR - kr, 0.2, 0.3));
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "torus", s.point("P")));
  add_direction(s, "dir", "P", pc, 0.4);
  add_tool(s, "normal_section", "ns", "torus", "P", {{"direction", "dir"}});
  ASSERT_TRUE(s.defined("ns")) << s.reason("ns");
  const auto& c = *std::get<CurveValue>(s.value_of("ns")).curve;
  EXPECT_LT((c.nearest_point(s.point("P")) - s.point("P")).norm(), 1e-9);
  const Vec3 plane_normal = pc.normal.cross(std::cos(0.4) * pc.dir1 + std::sin(0.4) * pc.dir2).normalized();
  for (int k = 0; k <= 8; ++k) {
    const double t = c.first_parameter() + (c.last_parameter() - c.first_parameter()) * k / 8;
    EXPECT_NEAR((c.point(t) - s.point("P")).dot(plane_normal), 0.0, 1e-9);
  }
}

// On the inside of the torus near (0.2, 2, 0.3), OpenCASCADE's section by
// the normal plane along dir1 has parts whose ends cannot be refined onto
// both surfaces (they run into a point where the plane touches the torus).
// The part through P is kept up to where refining succeeds: defined, in its
// plane, through P, and its curvature there is Euler's.
TEST(NormalSection, DefinedUpToWhereItsSectionCanNoLongerBeRefined) {
  Scene s(kTorus);
  glue(s, "P", "torus", Vec3(0.2, 2, 0.3));
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "torus", s.point("P")));
  const double t = 0.05;
  add_direction(s, "dir", "P", pc, t);
  add_tool(s, "normal_section", "ns", "torus", "P", {{"direction", "dir"}});
  ASSERT_TRUE(s.defined("ns")) << s.reason("ns");
  const auto& c = *std::get<CurveValue>(s.value_of("ns")).curve;
  EXPECT_LT((c.nearest_point(s.point("P")) - s.point("P")).norm(), 1e-9);
  const Vec3 plane_normal = pc.normal.cross(std::cos(t) * pc.dir1 + std::sin(t) * pc.dir2).normalized();
  for (int k = 0; k <= 16; ++k) {
    const Vec3 q = c.point(c.first_parameter() + (c.last_parameter() - c.first_parameter()) * k / 16);
    EXPECT_NEAR((q - s.point("P")).dot(plane_normal), 0.0, 1e-9) << k;
    // On the torus: (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2.
    EXPECT_NEAR(std::hypot(std::hypot(q.x(), q.y()) - kR, q.z()), kr, 1e-9) << k;
  }
  s.c.apply(json{{"op", "curvature"}, {"id", "kn"}, {"curve", "ns"}, {"point", "P"}});
  const double euler = pc.k1 * std::cos(t) * std::cos(t) + pc.k2 * std::sin(t) * std::sin(t);
  EXPECT_NEAR(s.value("kn"), std::abs(euler), 1e-8);
  EXPECT_NO_THROW(construction_to_text(s.c));
}

// Twelve directions at four points inside the torus, where plane sections
// run into nodes: every one has its section, with Euler's curvature.
TEST(NormalSection, EveryDirectionHasASectionInsideATorus) {
  Scene s(kTorus);
  const std::vector<Vec3> near = {Vec3(0.2, 2, 0.3), Vec3(-1.4, -1.4, -0.5), Vec3(kR - kr, -0.2, 0.1),
                                  Vec3(1.5, 1.2, 0.6)};
  int defined = 0;
  for (std::size_t n = 0; n < near.size(); ++n) {
    const std::string p = "P" + std::to_string(n);
    glue(s, p, "torus", near[n]);
    const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, "torus", s.point(p)));
    ASSERT_EQ(pc.classification, "hyperbolic") << p;
    for (int i = 0; i < 12; ++i) {
      const double t = i * kPi / 12;
      const std::string id = p + "_" + std::to_string(i);
      add_direction(s, "dir" + id, p, pc, t);
      add_tool(s, "normal_section", "ns" + id, "torus", p, {{"direction", "dir" + id}});
      s.c.apply(json{{"op", "curvature"}, {"id", "k" + id}, {"curve", "ns" + id}, {"point", p}});
      if (!s.defined("k" + id)) {
        ADD_FAILURE() << id << ": " << s.reason("ns" + id) << s.reason("k" + id);
        continue;
      }
      ++defined;
      const double euler = pc.k1 * std::cos(t) * std::cos(t) + pc.k2 * std::sin(t) * std::sin(t);
      EXPECT_NEAR(s.value("k" + id), std::abs(euler), 1e-8) << id;
    }
  }
  EXPECT_EQ(defined, 48);
  EXPECT_NO_THROW(construction_to_text(s.c));
}

TEST(NormalSection, RejectsADirectionThatIsNotTangent) {
  Scene s(R"({"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "sphere", "id": "S", "center": "O", "radius": 1}
{"op": "point", "id": "up", "at": [2, 0.1, 0]})");
  glue(s, "P", "S", Vec3(1, 0, 0));
  s.apply(R"({"op": "line", "id": "steep", "through": ["P", "up"]})");
  try {
    add_tool(s, "normal_section", "ns", "S", "P", {{"direction", "steep"}});
    ADD_FAILURE() << "a direction off the tangent plane was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not tangent"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(s.c.find("ns"));
}

TEST(OsculatingParaboloid, HasTheSurfacesPointNormalAndPrincipalCurvatures) {
  Scene s(std::string(kTorus) + kSaddle);
  glue(s, "Po", "torus", Vec3(kR + kr, 0.3, 0.2));
  glue(s, "Pi", "torus", Vec3(kR - kr, -0.2, 0.3));
  glue(s, "Pt", "torus", Vec3(kR * std::cos(1.0), kR * std::sin(1.0), kr));
  glue(s, "Ps", "s", Vec3(0.2, -0.3, -0.06));
  for (const auto& [p, surface] : {std::pair{"Po", "torus"}, {"Pi", "torus"}, {"Pt", "torus"}, {"Ps", "s"}}) {
    const std::string id = std::string("op") + p;
    add_tool(s, "osculating_paraboloid", id, surface, p, {{"scale", 0.5}});
    ASSERT_TRUE(s.defined(id)) << s.reason(id);
    glue(s, id + "_P", id, s.point(p));
    EXPECT_LT((s.point(id + "_P") - s.point(p)).norm(), 1e-10);
    s.c.apply(json{{"op", "principal_curvatures"}, {"id", id + "_pc"}, {"surface", id}, {"point", id + "_P"}});
    s.c.apply(json{{"op", "principal_curvatures"}, {"id", std::string("pc") + p}, {"surface", surface}, {"point", p}});
    const std::string a = id + "_pc", b = std::string("pc") + p;
    EXPECT_NEAR(s.num(a, "k1"), s.num(b, "k1"), 1e-10) << p;
    EXPECT_NEAR(s.num(a, "k2"), s.num(b, "k2"), 1e-10) << p;
    EXPECT_LT((s.vec(a, "normal") - s.vec(b, "normal")).norm(), 1e-10) << p;
    EXPECT_EQ(s.json(a)["class"], s.json(b)["class"]) << p;
  }
  // The patch spans |u|, |v| <= scale over the tangent plane: its area is
  // (2 scale)^2 = 1 plus what its curvature lifts it by.
  EXPECT_GT(s.num("opPs", "area"), 1.0);
  EXPECT_LT(s.num("opPs", "area"), 1.5);
}

TEST(AsymptoticDirections, AreTheAxesOnTheSaddleAtItsCentre) {
  Scene s(kSaddle);
  glue(s, "P", "s", Vec3(0, 0, 0));
  add_tool(s, "asymptotic_directions", "a0", "s", "P");
  add_tool(s, "asymptotic_directions", "a1", "s", "P", {{"index", 1}});
  ASSERT_TRUE(s.defined("a0")) << s.reason("a0");
  const Vec3 d0 = s.vec("a0", "direction"), d1 = s.vec("a1", "direction");
  EXPECT_NEAR(std::abs(d0.x() * d0.y()), 0.0, 1e-12);  // one along x, the other along y
  EXPECT_NEAR(std::abs(d0.dot(d1)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(d0.x()) + std::abs(d1.x()), 1.0, 1e-12);
  // `set index` switches the line to the other direction.
  s.apply(R"({"op": "set", "id": "a0", "index": 1})");
  EXPECT_LT((s.vec("a0", "direction") - d1).norm(), 1e-15);
}

TEST(AsymptoticDirections, HaveNormalCurvatureZeroAndNoMeusnierSphereInsideATorus) {
  Scene s(kTorus);
  glue(s, "P", "torus", Vec3(kR - kr, 0.4, 0.5));
  for (int i = 0; i < 2; ++i) {
    const std::string a = "a" + std::to_string(i);
    add_tool(s, "asymptotic_directions", a, "torus", "P", {{"index", i}});
    ASSERT_TRUE(s.defined(a)) << s.reason(a);
    EXPECT_NEAR(compute_normal_curvature(jet_near(s, "torus", s.point("P")), s.vec(a, "direction")), 0.0, 1e-12);
    add_tool(s, "meusnier_sphere", "m" + a, "torus", "P", {{"direction", a}});
    EXPECT_FALSE(s.defined("m" + a));
    EXPECT_NE(s.reason("m" + a).find("asymptotic"), std::string::npos) << s.reason("m" + a);
  }
}

TEST(AsymptoticDirections, UndefinedAtEllipticParabolicAndPlanarPointsSayingWhy) {
  Scene s(std::string(kTorus) + R"({"op": "point", "id": "Q0", "at": [0, 0, 5]}
{"op": "point", "id": "Q1", "at": [1, 0, 5]}
{"op": "point", "id": "Q2", "at": [0, 1, 5]}
{"op": "plane", "id": "pl", "through": ["Q0", "Q1", "Q2"]})");
  glue(s, "Po", "torus", Vec3(kR + kr, 0.3, 0.2));
  glue(s, "Pt", "torus", Vec3(kR * std::cos(1.0), kR * std::sin(1.0), kr));
  add_tool(s, "asymptotic_directions", "ao", "torus", "Po");
  add_tool(s, "asymptotic_directions", "at", "torus", "Pt");
  add_tool(s, "asymptotic_directions", "ap", "pl", "Q0");
  EXPECT_NE(s.reason("ao").find("never vanishes"), std::string::npos) << s.reason("ao");
  EXPECT_NE(s.reason("at").find("coincide"), std::string::npos) << s.reason("at");
  EXPECT_NE(s.reason("ap").find("every direction"), std::string::npos) << s.reason("ap");
  // Dragged inside, the outer one becomes defined.
  s.apply(R"({"op": "move", "id": "Po", "to": [2, 0.1, 0.1]})");
  EXPECT_TRUE(s.defined("ao")) << s.reason("ao");
}

/// The figures of docs/accuracy.md ("Surface curvature tools"): the worst
/// error of each tool over points of the sphere, the torus (outside, inside)
/// and the NURBS saddle, printed as Markdown rows.
TEST(SurfaceCurvatureAccuracy, WorstErrorsAgainstTheClosedForms) {
  Scene s(std::string(kTorus) + kSaddle + R"({"op": "point", "id": "O", "at": [0, 0, 5]}
{"op": "sphere", "id": "S", "center": "O", "radius": 2.5})");
  struct Where {
    std::string surface;
    Vec3 near;
  };
  const std::vector<Where> points = {{"S", Vec3(1, 1, 7)},           {"torus", Vec3(kR + kr, 0.3, 0.2)},
                                     {"torus", Vec3(-1.4, -1.4, -0.5)}, {"torus", Vec3(-0.5, 3.9, 0.4)},
                                     {"s", Vec3(0.2, -0.3, -0.06)},  {"s", Vec3(-0.6, 0.4, -0.24)}};
  double euler = 0, paraboloid = 0, conic = 0, asymptotic = 0;
  int n = 0;
  for (const Where& w : points) {
    const std::string p = "P" + std::to_string(n++);
    glue(s, p, w.surface, w.near);
    const PrincipalCurvatures pc = compute_principal_curvatures(jet_near(s, w.surface, s.point(p)));
    for (int i = 0; i < 6; ++i) {
      const double t = 0.05 + i * kPi / 6;
      const std::string id = p + "_" + std::to_string(i);
      add_direction(s, "dir" + id, p, pc, t);
      s.c.apply(json{{"op", "normal_section"}, {"id", "ns" + id}, {"surface", w.surface}, {"point", p},
                     {"direction", "dir" + id}});
      s.c.apply(json{{"op", "curvature"}, {"id", "k" + id}, {"curve", "ns" + id}, {"point", p}});
      const double exact = std::abs(pc.k1 * std::cos(t) * std::cos(t) + pc.k2 * std::sin(t) * std::sin(t));
      euler = std::max(euler, std::abs(s.value("k" + id) - exact) / std::max(std::abs(pc.k1), std::abs(pc.k2)));
    }
    add_tool(s, "osculating_paraboloid", "op" + p, w.surface, p);
    glue(s, "op" + p + "_P", "op" + p, s.point(p));
    const PrincipalCurvatures po = compute_principal_curvatures(jet_near(s, "op" + p, s.point(p)));
    paraboloid = std::max({paraboloid, std::abs(po.k1 - pc.k1), std::abs(po.k2 - pc.k2)});
    add_tool(s, "dupin_indicatrix", "d" + p, w.surface, p, {{"scale", 0.3}});
    conic = std::max(conic, check_conic(s, "d" + p, pc, 0.3).conic);
    if (pc.classification == "hyperbolic")
      for (int i = 0; i < 2; ++i) {
        const std::string a = "a" + p + std::to_string(i);
        add_tool(s, "asymptotic_directions", a, w.surface, p, {{"index", i}});
        asymptotic = std::max(asymptotic, std::abs(compute_normal_curvature(jet_near(s, w.surface, s.point(p)),
                                                                            s.vec(a, "direction"))) /
                                              std::max(std::abs(pc.k1), std::abs(pc.k2)));
      }
  }
  std::printf("| normal section: curvature vs Euler's k1 cos^2 t + k2 sin^2 t (rel. to max |k|) | %.1e |\n", euler);
  std::printf("| osculating paraboloid: k1, k2 vs the surface's (abs, 1/m) | %.1e |\n", paraboloid);
  std::printf("| Dupin indicatrix: max |k1 x^2 + k2 y^2 -+ 1| of its points | %.1e |\n", conic);
  std::printf("| asymptotic directions: normal curvature (rel. to max |k|) | %.1e |\n", asymptotic);
  EXPECT_LT(euler, 1e-8);
  EXPECT_LT(paraboloid, 1e-10);
  EXPECT_LT(conic, 1e-12);
  EXPECT_LT(asymptotic, 1e-12);
}

}  // namespace
}  // namespace c3d::test
