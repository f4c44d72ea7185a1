// Sweeps, surface curvatures and operations on solids against closed forms,
// through scenes:
//  * the right helicoid (helical sweep of a segment perpendicular to the
//    axis): K = -c^2/(rho^2 + c^2)^2, H = 0, and its area;
//  * the tubular helicoid (helical sweep of a sphere): Pappus' area for tubes;
//  * surfaces of revolution (cylinder, torus) and translation surfaces (the
//    cylinder of the seed's section 4.5.2 both ways round);
//  * principal curvatures on every kind of surface, Meusnier spheres and their
//    undefined (asymptotic) case;
//  * booleans and slices of boxes (and a box with a cylinder and a sphere);
//  * a helix's parameter, height and angle set live and undone;
//  * an intersection following its branch while the ordering of the parts
//    changes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/core/surface_differential_geometry.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

/// prefix + decimal n (an id).
std::string name(const char* prefix, long n) {
  std::string s(prefix);
  return s.append(std::to_string(n));
}

json at(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

void add_point(Scene& s, const std::string& id, const Vec3& p) {
  s.c.apply(json{{"op", "point"}, {"id", id}, {"at", at(p)}});
}

::testing::AssertionResult near_relative(double a, double b, double tol) {
  if (std::abs(a - b) <= tol * std::abs(b)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative error "
                                       << std::abs(a - b) / std::abs(b) << " > " << tol;
}

/// Glues `id` to `surface` near q and adds its principal curvatures `pc_id`.
void curvatures_near(Scene& s, const std::string& surface, const std::string& id, const Vec3& q,
                     const std::string& pc_id) {
  s.c.apply(json{{"op", "point_on"}, {"id", id}, {"object", surface}, {"near", at(q)}});
  s.c.apply(json{{"op", "principal_curvatures"}, {"id", pc_id}, {"surface", surface}, {"point", id}});
}

void curvatures_at_uv(Scene& s, const std::string& surface, const std::string& id, double u,
                      double v, const std::string& pc_id) {
  s.c.apply(json{{"op", "point_on"}, {"id", id}, {"object", surface}, {"uv", {u, v}}});
  s.c.apply(json{{"op", "principal_curvatures"}, {"id", pc_id}, {"surface", surface}, {"point", id}});
}

/// The invariants of one curvatures object agree with each other.
void expect_consistent(const Scene& s, const std::string& pc) {
  const double k1 = s.num(pc, "k1"), k2 = s.num(pc, "k2");
  EXPECT_GE(k1, k2);
  EXPECT_NEAR(s.num(pc, "gaussian"), k1 * k2, 1e-13 * std::max(1.0, k1 * k1 + k2 * k2));
  EXPECT_NEAR(s.num(pc, "mean"), 0.5 * (k1 + k2), 1e-13 * std::max(1.0, std::abs(k1) + std::abs(k2)));
  const Vec3 d1 = s.vec(pc, "dir1"), d2 = s.vec(pc, "dir2"), n = s.vec(pc, "normal");
  EXPECT_NEAR(d1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(d2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_NEAR(d1.dot(d2), 0.0, 1e-12);
  EXPECT_NEAR(d1.dot(n), 0.0, 1e-12);
  EXPECT_VEC_NEAR(n.cross(d1), d2, 1e-12);
}

const char* const kZAxis = R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 1]}
{"op": "line", "id": "ax", "through": ["A", "B"]}
)";

// ---- helical sweeps ----

double helicoid_area(double R, double c, double phi) {
  const double w = std::sqrt(R * R + c * c);
  return 0.5 * phi * (R * w + c * c * std::log((R + w) / std::abs(c)));
}

TEST(Sweeps, RightHelicoidCurvaturesAreTheClosedForm) {
  const double R = 2.0;
  for (double c : {0.5, -0.8}) {
    SCOPED_TRACE("c = " + std::to_string(c));
    Scene s(kZAxis);
    add_point(s, "E", Vec3(R, 0, 0));
    s.apply(R"({"op": "line", "id": "seg", "through": ["A", "E"]})");
    s.c.apply(json{{"op", "helical_sweep"}, {"id", "hel"}, {"axis", "ax"}, {"profile", "seg"},
                   {"parameter", c}, {"angle", 720}});
    // Through the language at a few points (glued by uv = (rho, sigma))...
    int n = 0;
    for (const auto& [u, v] : {std::pair{0.0, 0.5}, std::pair{0.7, 2.0}, std::pair{1.8, 11.0}}) {
      const std::string id = name("P", n), pc = name("pc", n++);
      curvatures_at_uv(s, "hel", id, u, v, pc);
      const Vec3 p = s.point(id);
      const double rho = std::hypot(p.x(), p.y());
      EXPECT_NEAR(rho, u, 1e-12);
      EXPECT_NEAR(p.z(), c * v, 1e-12 * std::max(1.0, std::abs(c * v)));
      const double K = -c * c / std::pow(rho * rho + c * c, 2);
      EXPECT_TRUE(near_relative(s.num(pc, "gaussian"), K, 1e-9)) << id;
      EXPECT_NEAR(s.num(pc, "mean"), 0.0, 1e-9) << id;
      EXPECT_TRUE(near_relative(s.num(pc, "k1"), std::abs(c) / (rho * rho + c * c), 1e-9));
      EXPECT_EQ(s.json(pc)["class"], "hyperbolic");
      expect_consistent(s, pc);
    }
    // ...and on the surface's own jet over a grid.
    const SurfacePtr surface = as_surface(s.value_of("hel"));
    for (double u : {0.0, 0.25, 1.0, 1.5, 2.0}) {
      for (double v : {0.0, 0.5, 2.0, 5.0, 9.0, 4 * kPi}) {
        const SurfaceJet j = surface->jet(u, v);
        const double rho = std::hypot(j.p.x(), j.p.y());
        const PrincipalCurvatures pc = compute_principal_curvatures(j);
        EXPECT_TRUE(near_relative(pc.gaussian, -c * c / std::pow(rho * rho + c * c, 2), 1e-9))
            << "u = " << u << ", v = " << v;
        EXPECT_NEAR(pc.mean, 0.0, 1e-9) << "u = " << u << ", v = " << v;
        EXPECT_EQ(pc.classification, "hyperbolic");
      }
    }
  }
}

TEST(Sweeps, RightHelicoidAreaIsTheClosedForm) {
  const double R = 2.0;
  for (double c : {0.5, 1.5, -0.3}) {
    for (double degrees : {90.0, 360.0, 540.0}) {
      SCOPED_TRACE("c = " + std::to_string(c) + ", angle = " + std::to_string(degrees));
      Scene s(kZAxis);
      add_point(s, "E", Vec3(R, 0, 0));
      s.apply(R"({"op": "line", "id": "seg", "through": ["A", "E"]})");
      s.c.apply(json{{"op", "helical_sweep"}, {"id", "hp"}, {"axis", "ax"}, {"profile", "seg"},
                     {"parameter", c}, {"angle", degrees}});
      s.c.apply(json{{"op", "helical_sweep"}, {"id", "hh"}, {"axis", "ax"}, {"profile", "seg"},
                     {"height", 2 * kPi * c}, {"angle", degrees}});
      s.c.apply(json{{"op", "area"}, {"id", "ap"}, {"of", "hp"}});
      s.c.apply(json{{"op", "area"}, {"id", "ah"}, {"of", "hh"}});
      const double expected = helicoid_area(R, c, degrees * kPi / 180);
      EXPECT_TRUE(near_relative(s.value("ap"), expected, 1e-9));
      EXPECT_TRUE(near_relative(s.value("ah"), expected, 1e-9));
    }
  }
}

TEST(Sweeps, TubularHelicoidAreaIsTubeCircumferenceTimesHelixLength) {
  for (double tube : {0.1, 0.3, 1.0}) {
    for (double degrees : {360.0, 720.0, 200.0}) {
      SCOPED_TRACE("tube = " + std::to_string(tube) + ", angle = " + std::to_string(degrees));
      const double r = 2.0, c = 0.5;
      Scene s(kZAxis);
      add_point(s, "M", Vec3(r, 0, 0));
      s.c.apply(json{{"op", "sphere"}, {"id", "ball"}, {"center", "M"}, {"radius", tube}});
      s.c.apply(json{{"op", "helical_sweep"}, {"id", "tube"}, {"axis", "ax"}, {"profile", "ball"},
                     {"parameter", c}, {"angle", degrees}});
      s.c.apply(json{{"op", "helix"}, {"id", "spine"}, {"axis", "ax"}, {"point", "M"},
                     {"parameter", c}, {"angle", degrees}});
      s.apply(R"({"op": "area", "id": "A_tube", "of": "tube"})");
      s.apply(R"({"op": "length", "id": "L_spine", "of": "spine"})");
      const double helix_length = degrees * kPi / 180 * std::hypot(r, c);
      EXPECT_TRUE(near_relative(s.value("L_spine"), helix_length, 1e-12));
      EXPECT_TRUE(near_relative(s.value("A_tube"), 2 * kPi * tube * helix_length, 1e-8));
    }
  }
}

// ---- surfaces of revolution ----

TEST(Sweeps, RevolvedSegmentParallelToTheAxisIsACylinder) {
  const double r = 1.5, h = 2.0;
  for (double degrees : {360.0, 180.0}) {
    SCOPED_TRACE("angle = " + std::to_string(degrees));
    Scene s(kZAxis);
    add_point(s, "S0", Vec3(r, 0, 0));
    add_point(s, "S1", Vec3(r, 0, h));
    s.apply(R"({"op": "line", "id": "seg", "through": ["S0", "S1"]})");
    s.c.apply(json{{"op", "revolve"}, {"id", "cyl"}, {"profile", "seg"}, {"axis", "ax"}, {"angle", degrees}});
    s.apply(R"({"op": "area", "id": "a", "of": "cyl"})");
    EXPECT_TRUE(near_relative(s.value("a"), degrees / 360 * 2 * kPi * r * h, 1e-12));
    int n = 0;
    for (double theta : {0.3, 1.2, 2.9}) {
      const std::string id = name("P", n), pc = name("pc", n++);
      curvatures_near(s, "cyl", id, Vec3(r * std::cos(theta), r * std::sin(theta), 0.7), pc);
      EXPECT_NEAR(std::hypot(s.point(id).x(), s.point(id).y()), r, 1e-12);
      EXPECT_NEAR(s.num(pc, "gaussian"), 0.0, 1e-12);
      const double k1 = s.num(pc, "k1"), k2 = s.num(pc, "k2");
      const double big = std::abs(k1) > std::abs(k2) ? k1 : k2, small = big == k1 ? k2 : k1;
      EXPECT_NEAR(std::abs(big), 1 / r, 1e-12);
      EXPECT_NEAR(small, 0.0, 1e-12);
      EXPECT_EQ(s.json(pc)["class"], "parabolic");
      expect_consistent(s, pc);
    }
  }
}

TEST(Sweeps, RevolvedCircleIsATorus) {
  const double R = 3.0, r = 1.0;
  Scene s(kZAxis);
  add_point(s, "C", Vec3(R, 0, 0));
  add_point(s, "Cp", Vec3(R + r, 0, 0));
  add_point(s, "Cq", Vec3(R, 0, 1));
  s.apply(R"({"op": "circle", "id": "k", "center": "C", "point": "Cp", "plane_point": "Cq"})");
  s.apply(R"({"op": "revolve", "id": "torus", "profile": "k", "axis": "ax"})");
  s.apply(R"({"op": "area", "id": "a", "of": "torus"})");
  EXPECT_TRUE(near_relative(s.value("a"), 4 * kPi * kPi * R * r, 1e-12));
  // Outer equator: K = 1/(r (R + r)), elliptic; inner: -1/(r (R - r)),
  // hyperbolic; top circle: K = 0, parabolic.
  for (double theta : {0.4, 2.0, 4.4}) {
    const Vec3 radial(std::cos(theta), std::sin(theta), 0);
    const std::string n = std::to_string(int(theta * 10));
    curvatures_near(s, "torus", "O" + n, (R + r) * radial, "po" + n);
    curvatures_near(s, "torus", "I" + n, (R - r) * radial, "pi" + n);
    curvatures_near(s, "torus", "T" + n, R * radial + Vec3(0, 0, r), "pt" + n);
    EXPECT_TRUE(near_relative(s.num("po" + n, "gaussian"), 1 / (r * (R + r)), 1e-12));
    EXPECT_TRUE(near_relative(s.num("pi" + n, "gaussian"), -1 / (r * (R - r)), 1e-12));
    EXPECT_NEAR(s.num("pt" + n, "gaussian"), 0.0, 1e-12);
    EXPECT_EQ(s.json("po" + n)["class"], "elliptic");
    EXPECT_EQ(s.json("pi" + n)["class"], "hyperbolic");
    EXPECT_EQ(s.json("pt" + n)["class"], "parabolic");
    // At the outer equator |k| = 1/r across the tube and 1/(R + r) along it.
    EXPECT_NEAR(std::max(std::abs(s.num("po" + n, "k1")), std::abs(s.num("po" + n, "k2"))), 1 / r, 1e-12);
    EXPECT_NEAR(std::min(std::abs(s.num("po" + n, "k1")), std::abs(s.num("po" + n, "k2"))),
                1 / (R + r), 1e-12);
    for (const char* p : {"po", "pi", "pt"}) expect_consistent(s, p + n);
  }
}

// ---- general sweeps ----

TEST(Sweeps, CircleAlongASegmentIsACylinder) {
  const double r = 1.2, L = 2.5;
  Scene s;
  add_point(s, "O", Vec3(0, 0, 0));
  add_point(s, "X", Vec3(r, 0, 0));
  add_point(s, "Y", Vec3(0, 1, 0));
  add_point(s, "Top", Vec3(0, 0, L));
  s.apply(R"({"op": "circle", "id": "k", "center": "O", "point": "X", "plane_point": "Y"})");
  s.apply(R"({"op": "line", "id": "seg", "through": ["O", "Top"]})");
  s.apply(R"({"op": "general_sweep", "id": "g", "path": "seg", "profiles": ["k"]})");
  s.apply(R"({"op": "area", "id": "a", "of": "g"})");
  EXPECT_TRUE(near_relative(s.value("a"), 2 * kPi * r * L, 1e-12));
  curvatures_near(s, "g", "P", Vec3(0, r, 1.0), "pc");
  EXPECT_EQ(s.json("pc")["class"], "parabolic");
  EXPECT_NEAR(std::max(std::abs(s.num("pc", "k1")), std::abs(s.num("pc", "k2"))), 1 / r, 1e-12);
}

TEST(Sweeps, SeedCylinderBothWaysRoundHasTheSameArea) {
  // Seed section 4.5.2: a cylinder is a circle moved along a straight line
  // and also a straight line moved along the circle.
  const double r = 0.8, L = 3.0;
  Scene s;
  add_point(s, "O", Vec3(1, 2, 0));
  add_point(s, "X", Vec3(1 + r, 2, 0));
  add_point(s, "Y", Vec3(1, 3, 0));
  add_point(s, "Top", Vec3(1, 2, L));
  add_point(s, "Xtop", Vec3(1 + r, 2, L));
  s.apply(R"({"op": "circle", "id": "k", "center": "O", "point": "X", "plane_point": "Y"})");
  s.apply(R"({"op": "line", "id": "axis", "through": ["O", "Top"]})");
  s.apply(R"({"op": "line", "id": "gen", "through": ["X", "Xtop"]})");
  s.apply(R"({"op": "general_sweep", "id": "circle_along_line", "path": "axis", "profiles": ["k"]})");
  s.apply(R"({"op": "general_sweep", "id": "line_along_circle", "path": "k", "profiles": ["gen"]})");
  s.apply(R"({"op": "area", "id": "a1", "of": "circle_along_line"})");
  s.apply(R"({"op": "area", "id": "a2", "of": "line_along_circle"})");
  const double expected = 2 * kPi * r * L;
  EXPECT_TRUE(near_relative(s.value("a1"), expected, 1e-12));
  EXPECT_TRUE(near_relative(s.value("a2"), expected, 1e-12));
  // Both are the same point set: points of one lie on the other, with the
  // same curvatures.
  const SurfacePtr s1 = as_surface(s.value_of("circle_along_line")),
                   s2 = as_surface(s.value_of("line_along_circle"));
  for (const auto& [u, v] : {std::pair{0.3, 0.2}, std::pair{2.0, 1.7}, std::pair{5.5, 2.9}}) {
    const Vec3 p = s1->point(u, v);
    const Vec2 uv = s2->nearest_uv(p);
    EXPECT_LE((s2->point(uv.x(), uv.y()) - p).norm(), 1e-12);
  }
  for (const char* g : {"circle_along_line", "line_along_circle"}) {
    const std::string id = std::string("P_") + g, pc = std::string("pc_") + g;
    curvatures_near(s, g, id, Vec3(1 + r * std::cos(2.0), 2 + r * std::sin(2.0), 1.3), pc);
    EXPECT_VEC_NEAR(s.point(id), Vec3(1 + r * std::cos(2.0), 2 + r * std::sin(2.0), 1.3), 1e-12);
    EXPECT_EQ(s.json(pc)["class"], "parabolic");
    EXPECT_NEAR(std::abs(s.num(pc, "mean")), 0.5 / r, 1e-12);
  }
  // Two profiles give two patches: the areas add.
  s.apply(R"({"op": "general_sweep", "id": "two", "path": "axis", "profiles": ["k", "gen"]})");
  s.apply(R"({"op": "area", "id": "a3", "of": "two"})");
  // The segment along the segment is a degenerate (zero-area) patch.
  EXPECT_TRUE(near_relative(s.value("a3"), expected, 1e-12));
}

// Regression (core bug, reported): the bounding box of an approximated sweep
// surface is evaluated over the surface's own parameter bounds on the OCCT
// B-spline interpolant, whose domain is [0, 1]^2, so OCCT extrapolates: the
// cylinder below (x, y in [-1, 1], z in [0, 1]) gets a box reaching x = -1354,
// y = -6018. Enable when SurfaceGeometry::bbox / ApproximatedSurface agree on
// the domain.
TEST(Sweeps, SweepBoundingBoxHoldsTheSurface) {
  Scene s(std::string(kZAxis) + R"(
{"op": "point", "id": "X", "at": [1, 0, 0]}
{"op": "point", "id": "Y", "at": [0, 1, 0]}
{"op": "point", "id": "E", "at": [2, 0, 0]}
{"op": "circle", "id": "k", "center": "A", "point": "X", "plane_point": "Y"}
{"op": "line", "id": "seg", "through": ["A", "E"]}
{"op": "general_sweep", "id": "g", "path": "ax", "profiles": ["k"]}
{"op": "revolve", "id": "disc", "profile": "seg", "axis": "ax"}
{"op": "helical_sweep", "id": "hel", "axis": "ax", "profile": "seg", "parameter": 0.5, "angle": 360}
)");
  const struct {
    const char* id;
    Vec3 lo, hi;
  } cases[] = {{"g", Vec3(-1, -1, 0), Vec3(1, 1, 1)},
               {"disc", Vec3(-2, -2, 0), Vec3(2, 2, 0)},
               {"hel", Vec3(-2, -2, 0), Vec3(2, 2, kPi)}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.id);
    const auto box = s.json(c.id)["bbox"];
    EXPECT_VEC_NEAR(to_vec(box[0]), c.lo, 1e-3);
    EXPECT_VEC_NEAR(to_vec(box[1]), c.hi, 1e-3);
  }
}

// ---- principal curvatures on every kind of surface ----

TEST(SurfaceCurvatures, SphereIsUmbilicEverywhere) {
  const Vec3 c(1, 2, 3);
  const double R = 1.5;
  Scene s;
  add_point(s, "C", c);
  s.c.apply(json{{"op", "sphere"}, {"id", "sph"}, {"center", "C"}, {"radius", R}});
  int n = 0;
  for (const Vec3& d : {Vec3(1, 0.3, 0.2), Vec3(-0.5, 1, -0.7), Vec3(0.1, -0.2, 1), Vec3(0, 0.6, -0.5)}) {
    const std::string id = name("P", n), pc = name("pc", n++);
    curvatures_near(s, "sph", id, c + R * d.normalized(), pc);
    EXPECT_EQ(s.json(pc)["class"], "umbilic");
    EXPECT_NEAR(std::abs(s.num(pc, "k1")), 1 / R, 1e-12);
    EXPECT_NEAR(s.num(pc, "k1"), s.num(pc, "k2"), 1e-12);
    EXPECT_NEAR(s.num(pc, "gaussian"), 1 / (R * R), 1e-12);
    // k1 = k2 = -1/R with the outward normal (the sphere bends away from N).
    const Vec3 N = s.vec(pc, "normal");
    EXPECT_NEAR(std::abs(N.dot((s.point(id) - c) / R)), 1.0, 1e-12);
    EXPECT_NEAR(s.num(pc, "mean") * N.dot(s.point(id) - c) / R, -1 / R, 1e-12);
    expect_consistent(s, pc);
  }
}

TEST(SurfaceCurvatures, PlaneIsPlanar) {
  Scene s(R"(
{"op": "point", "id": "A", "at": [0, 0, 1]}
{"op": "point", "id": "B", "at": [1, 0.5, 1.2]}
{"op": "point", "id": "C", "at": [-0.3, 1, 0.7]}
{"op": "plane", "id": "pl", "through": ["A", "B", "C"]}
)");
  curvatures_near(s, "pl", "P", Vec3(2, -1, 3), "pc");
  EXPECT_EQ(s.json("pc")["class"], "planar");
  EXPECT_EQ(s.num("pc", "k1"), 0.0);
  EXPECT_EQ(s.num("pc", "k2"), 0.0);
  EXPECT_EQ(s.num("pc", "gaussian"), 0.0);
}

TEST(SurfaceCurvatures, CylinderSolidFacesAreParabolicAndPlanar) {
  const double r = 0.7;
  Scene s(R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 2]}
{"op": "cylinder", "id": "cyl", "axis": ["A", "B"], "radius": 0.7}
)");
  for (double theta : {0.5, 2.5, 4.0}) {
    const std::string n = std::to_string(int(theta * 10));
    curvatures_near(s, "cyl", "P" + n, Vec3(r * std::cos(theta), r * std::sin(theta), 1.1), "pc" + n);
    EXPECT_EQ(s.json("pc" + n)["class"], "parabolic");
    const double k1 = s.num("pc" + n, "k1"), k2 = s.num("pc" + n, "k2");
    EXPECT_NEAR(std::max(std::abs(k1), std::abs(k2)), 1 / r, 1e-12);
    EXPECT_NEAR(std::min(std::abs(k1), std::abs(k2)), 0.0, 1e-12);
    // The direction of zero curvature is the generator (the axis).
    const std::string& zero_dir = std::abs(k1) < std::abs(k2) ? "dir1" : "dir2";
    EXPECT_NEAR(std::abs(s.vec("pc" + n, zero_dir.c_str()).z()), 1.0, 1e-12);
    expect_consistent(s, "pc" + n);
  }
  curvatures_near(s, "cyl", "Top", Vec3(0.2, 0.1, 2.0), "pc_top");
  EXPECT_EQ(s.json("pc_top")["class"], "planar");
}

TEST(SurfaceCurvatures, ConeFaceIsParabolicWithCosAlphaOverRho) {
  const double H = 2.0, Rb = 1.0;
  const double alpha = std::atan(Rb / H);  // half-angle at the apex
  Scene s(R"(
{"op": "point", "id": "Apex", "at": [0, 0, 2]}
{"op": "point", "id": "Base", "at": [0, 0, 0]}
{"op": "cone", "id": "cone", "apex": "Apex", "base_center": "Base", "radius": 1.0}
)");
  for (double z : {0.3, 0.8, 1.5}) {
    const double rho = Rb * (1 - z / H);
    const std::string n = std::to_string(int(z * 10));
    curvatures_near(s, "cone", "P" + n, Vec3(rho * std::cos(1.0 + z), rho * std::sin(1.0 + z), z), "pc" + n);
    EXPECT_EQ(s.json("pc" + n)["class"], "parabolic");
    const double k1 = s.num("pc" + n, "k1"), k2 = s.num("pc" + n, "k2");
    EXPECT_TRUE(near_relative(std::max(std::abs(k1), std::abs(k2)), std::cos(alpha) / rho, 1e-12));
    EXPECT_NEAR(s.num("pc" + n, "gaussian"), 0.0, 1e-12);
    expect_consistent(s, "pc" + n);
  }
}

/// The reference saddle of tests/reference/eval/saddle.jsonl: the biquadratic
/// Bezier patch is exactly z = x^2 - y^2 on [-1, 1]^2.
const char* const kSaddle = R"(
{"op": "point", "id": "S00", "at": [-1, -1, 0.0]}
{"op": "point", "id": "S01", "at": [-1, 0, 2.0]}
{"op": "point", "id": "S02", "at": [-1, 1, 0.0]}
{"op": "point", "id": "S10", "at": [0, -1, -2.0]}
{"op": "point", "id": "S11", "at": [0, 0, 0.0]}
{"op": "point", "id": "S12", "at": [0, 1, -2.0]}
{"op": "point", "id": "S20", "at": [1, -1, 0.0]}
{"op": "point", "id": "S21", "at": [1, 0, 2.0]}
{"op": "point", "id": "S22", "at": [1, 1, 0.0]}
{"op": "nurbs_surface", "id": "s", "control": [["S00", "S01", "S02"], ["S10", "S11", "S12"], ["S20", "S21", "S22"]], "degree_u": 2, "degree_v": 2}
)";

TEST(SurfaceCurvatures, NurbsSaddleIsTheGraphOfXSquaredMinusYSquared) {
  Scene s(kSaddle);
  int n = 0;
  for (const Vec2& xy : {Vec2(0.2, 0.1), Vec2(0, 0), Vec2(-0.6, 0.3), Vec2(0.5, -0.9)}) {
    const std::string id = name("P", n), pc = name("pc", n++);
    const double x = xy.x(), y = xy.y();
    curvatures_near(s, "s", id, Vec3(x, y, x * x - y * y), pc);
    EXPECT_VEC_NEAR(s.point(id), Vec3(x, y, x * x - y * y), 1e-12);
    const double W = 1 + 4 * x * x + 4 * y * y;
    EXPECT_TRUE(near_relative(s.num(pc, "gaussian"), -4 / (W * W), 1e-12));
    // Mean curvature with respect to the upward normal: 4 (y^2 - x^2) / W^1.5.
    const double up = s.vec(pc, "normal").z() > 0 ? 1.0 : -1.0;
    EXPECT_NEAR(up * s.num(pc, "mean"), 4 * (y * y - x * x) / std::pow(W, 1.5), 1e-12);
    EXPECT_EQ(s.json(pc)["class"], "hyperbolic");
    expect_consistent(s, pc);
  }
}

TEST(SurfaceCurvatures, InterpolatedSaddleIsHyperbolicAndNearTheClosedForm) {
  Scene s;
  std::vector<std::vector<std::string>> grid;
  for (int i = 0; i <= 10; ++i) {
    grid.emplace_back();
    for (int j = 0; j <= 10; ++j) {
      const double x = -1 + i / 5.0, y = -1 + j / 5.0;
      const std::string id = name("G", i) + name("_", j);
      add_point(s, id, Vec3(x, y, x * x - y * y));
      grid.back().push_back(id);
    }
  }
  s.c.apply(json{{"op", "interpolate_surface"}, {"id", "s"}, {"through", grid}});
  // It passes through the grid points.
  s.apply(R"({"op": "point_on", "id": "Q", "object": "s", "near": [0.2, -0.6, -0.32]})");
  EXPECT_VEC_NEAR(s.point("Q"), Vec3(0.2, -0.6, -0.32), 1e-9);
  int n = 0;
  for (const Vec2& xy : {Vec2(0.2, 0.1), Vec2(0, 0), Vec2(-0.4, 0.3)}) {
    const std::string id = name("P", n), pc = name("pc", n++);
    const double x = xy.x(), y = xy.y();
    curvatures_near(s, "s", id, Vec3(x, y, x * x - y * y), pc);
    const double W = 1 + 4 * x * x + 4 * y * y;
    EXPECT_EQ(s.json(pc)["class"], "hyperbolic");
    // An interpolant, not the surface itself: with iso-parametric parameters
    // its curvature is within 0.3% here (chord-length parameters were 13% off).
    EXPECT_TRUE(near_relative(s.num(pc, "gaussian"), -4 / (W * W), 0.005)) << id;
    expect_consistent(s, pc);
  }
}

// ---- Meusnier spheres ----

/// Adds a line through the glued point `p` along `d` (tangent) as `id`.
void tangent_line(Scene& s, const std::string& p, const Vec3& d, const std::string& id) {
  add_point(s, id + "_end", s.point(p) + d);
  s.c.apply(json{{"op", "line"}, {"id", id}, {"through", {p, id + "_end"}}});
}

TEST(MeusnierSphere, OnASphereItIsTheSphere) {
  const Vec3 c(0.5, -1, 2);
  const double R = 2.0;
  Scene s;
  add_point(s, "C", c);
  s.c.apply(json{{"op", "sphere"}, {"id", "sph"}, {"center", "C"}, {"radius", R}});
  const Vec3 q = c + R * Vec3(0.3, 0.5, 0.8).normalized();
  s.c.apply(json{{"op", "point_on"}, {"id", "P"}, {"object", "sph"}, {"near", at(q)}});
  const Vec3 n = (s.point("P") - c).normalized();
  const Vec3 e1 = n.cross(Vec3(0, 0, 1)).normalized(), e2 = n.cross(e1);
  for (double angle : {0.0, 0.7, 2.0}) {
    const std::string id = name("d", int(angle * 10));
    tangent_line(s, "P", std::cos(angle) * e1 + std::sin(angle) * e2, id);
    s.c.apply(json{{"op", "meusnier_sphere"}, {"id", "m" + id}, {"surface", "sph"}, {"point", "P"},
                   {"direction", id}});
    EXPECT_VEC_NEAR(s.vec("m" + id, "center"), c, 1e-12);
    EXPECT_NEAR(s.num("m" + id, "radius"), R, 1e-12);
  }
  // A curve through the point gives its tangent: a small circle of the
  // sphere through P has the sphere as its Meusnier sphere as well.
  add_point(s, "K1", c + R * Vec3(0.3, 0.5, 0.8).normalized());
  add_point(s, "K2", c + R * Vec3(0.5, 0.4, 0.8).normalized());
  add_point(s, "K3", c + R * Vec3(0.3, 0.2, 0.9).normalized());
  s.apply(R"({"op": "circle", "id": "small", "through": ["K1", "K2", "K3"]})");
  s.apply(R"({"op": "meusnier_sphere", "id": "mc", "surface": "sph", "point": "P", "direction": "small"})");
  EXPECT_VEC_NEAR(s.vec("mc", "center"), c, 1e-9);
  EXPECT_NEAR(s.num("mc", "radius"), R, 1e-9);
}

TEST(MeusnierSphere, OnACylinderTheRadiusIsOneOverTheNormalCurvature) {
  const double r = 0.7;
  Scene s(R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 2]}
{"op": "cylinder", "id": "cyl", "axis": ["A", "B"], "radius": 0.7}
{"op": "point_on", "id": "P", "object": "cyl", "near": [0.5, 0.5, 1.0]}
)");
  const Vec3 p = s.point("P");
  const Vec3 radial = Vec3(p.x(), p.y(), 0).normalized(), around = Vec3(0, 0, 1).cross(radial);
  for (double theta : {kPi / 2, kPi / 3, 0.2}) {
    // Euler: kappa_n = sin^2(theta) / r at angle theta from the generator.
    const std::string id = name("d", int(theta * 100));
    tangent_line(s, "P", std::cos(theta) * Vec3(0, 0, 1) + std::sin(theta) * around, id);
    s.c.apply(json{{"op", "meusnier_sphere"}, {"id", "m" + id}, {"surface", "cyl"}, {"point", "P"},
                   {"direction", id}});
    const double kn = std::pow(std::sin(theta), 2) / r;
    EXPECT_TRUE(near_relative(s.num("m" + id, "radius"), 1 / kn, 1e-12));
    // The centre lies on the normal through P, towards the axis.
    EXPECT_VEC_NEAR(s.vec("m" + id, "center"), p - radial / kn, 1e-11 / kn);
  }
  // Along the generator the normal curvature is 0: no sphere.
  tangent_line(s, "P", Vec3(0, 0, 1), "gen");
  s.apply(R"({"op": "meusnier_sphere", "id": "mg", "surface": "cyl", "point": "P", "direction": "gen"})");
  EXPECT_FALSE(s.defined("mg"));
  EXPECT_NE(s.reason("mg").find("asymptotic"), std::string::npos) << s.reason("mg");
  EXPECT_NE(s.reason("mg").find("normal curvature 0"), std::string::npos) << s.reason("mg");
}

TEST(MeusnierSphere, SaddleAsymptoticDirectionsHaveNone) {
  Scene s(kSaddle);
  s.apply(R"({"op": "point_on", "id": "O", "object": "s", "near": [0, 0, 0]})");
  ASSERT_VEC_NEAR(s.point("O"), Vec3(0, 0, 0), 1e-14);
  // z = x^2 - y^2 at the origin: kappa_n = 2 cos^2 - 2 sin^2 = 2 cos(2 phi).
  for (double phi : {0.0, 0.3, kPi / 2, 1.0}) {
    const std::string id = name("d", int(phi * 100));
    tangent_line(s, "O", Vec3(std::cos(phi), std::sin(phi), 0), id);
    s.c.apply(json{{"op", "meusnier_sphere"}, {"id", "m" + id}, {"surface", "s"}, {"point", "O"},
                   {"direction", id}});
    const double kn = 2 * std::cos(2 * phi);
    EXPECT_TRUE(near_relative(s.num("m" + id, "radius"), 1 / std::abs(kn), 1e-12));
    EXPECT_VEC_NEAR(s.vec("m" + id, "center"), Vec3(0, 0, 1 / kn), 1e-12 / std::abs(kn));
  }
  for (const Vec3& d : {Vec3(1, 1, 0), Vec3(1, -1, 0)}) {
    const std::string id = d.y() > 0 ? "asym_plus" : "asym_minus";
    tangent_line(s, "O", d, id);
    s.c.apply(json{{"op", "meusnier_sphere"}, {"id", "m" + id}, {"surface", "s"}, {"point", "O"},
                   {"direction", id}});
    EXPECT_FALSE(s.defined("m" + id));
    EXPECT_NE(s.reason("m" + id).find("asymptotic"), std::string::npos) << s.reason("m" + id);
  }
  // A direction that is not tangent is rejected.
  tangent_line(s, "O", Vec3(0, 0.2, 1), "steep");
  EXPECT_THROW(s.apply(R"({"op": "meusnier_sphere", "surface": "s", "point": "O", "direction": "steep"})"),
               CommandError);
}

// ---- booleans and slices ----

const char* const kTwoBoxes = R"(
{"op": "point", "id": "A0", "at": [0, 0, 0]}
{"op": "point", "id": "A1", "at": [2, 2, 2]}
{"op": "point", "id": "B0", "at": [1, 0.5, -1]}
{"op": "point", "id": "B1", "at": [3, 2.5, 1.5]}
{"op": "cuboid", "id": "a", "corner": "A0", "opposite": "A1"}
{"op": "cuboid", "id": "b", "corner": "B0", "opposite": "B1"}
)";

TEST(Booleans, TwoBoxes) {
  Scene s(kTwoBoxes);
  s.apply(R"({"op": "union", "id": "u", "of": ["a", "b"]})");
  s.apply(R"({"op": "difference", "id": "d", "of": ["a", "b"]})");
  s.apply(R"({"op": "difference", "id": "e", "of": ["b", "a"]})");
  s.apply(R"({"op": "intersection", "id": "i", "of": ["a", "b"]})");
  s.apply(R"({"op": "volume", "id": "vi", "of": "i"})");
  // a = 8, b = 2 x 2 x 2.5 = 10, common [1,2] x [0.5,2] x [0,1.5] = 2.25.
  EXPECT_TRUE(near_relative(s.num("a", "volume"), 8.0, 1e-12));
  EXPECT_TRUE(near_relative(s.num("b", "volume"), 10.0, 1e-12));
  EXPECT_TRUE(near_relative(s.num("i", "volume"), 2.25, 1e-12));
  EXPECT_TRUE(near_relative(s.value("vi"), 2.25, 1e-12));
  EXPECT_TRUE(near_relative(s.num("u", "volume"), 15.75, 1e-12));
  EXPECT_TRUE(near_relative(s.num("d", "volume"), 5.75, 1e-12));
  EXPECT_TRUE(near_relative(s.num("e", "volume"), 7.75, 1e-12));
  EXPECT_TRUE(near_relative(s.num("i", "area"), 2 * (1 * 1.5 + 1 * 1.5 + 1.5 * 1.5), 1e-12));
  // Dependents follow: moving a corner changes the common part.
  s.apply(R"({"op": "move", "id": "A1", "to": [1.5, 2, 2]})");
  EXPECT_TRUE(near_relative(s.num("i", "volume"), 0.5 * 1.5 * 1.5, 1e-12));
  // Disjoint boxes have no common part.
  s.apply(R"({"op": "move", "id": "A1", "to": [0.5, 2, 2]})");
  EXPECT_FALSE(s.defined("i"));
  EXPECT_FALSE(s.reason("i").empty());
}

TEST(Booleans, BoxAndCylinder) {
  Scene s(R"(
{"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "point", "id": "T", "at": [0, 0, 2]}
{"op": "point", "id": "F", "at": [2, 2, 2]}
{"op": "cuboid", "id": "box", "corner": "O", "opposite": "F"}
{"op": "cylinder", "id": "cyl", "axis": ["O", "T"], "radius": 1.0}
{"op": "union", "id": "u", "of": ["box", "cyl"]}
{"op": "difference", "id": "d", "of": ["box", "cyl"]}
{"op": "intersection", "id": "i", "of": ["box", "cyl"]}
)");
  // The box holds a quarter of the cylinder (volume 2 pi).
  EXPECT_TRUE(near_relative(s.num("i", "volume"), kPi / 2, 1e-9));
  EXPECT_TRUE(near_relative(s.num("u", "volume"), 8 + 2 * kPi - kPi / 2, 1e-9));
  EXPECT_TRUE(near_relative(s.num("d", "volume"), 8 - kPi / 2, 1e-9));
  // Quarter cylinder: two quarter discs, a quarter mantle, two 1 x 2 walls.
  EXPECT_TRUE(near_relative(s.num("i", "area"), kPi / 2 + kPi + 4, 1e-9));
}

TEST(Booleans, BoxAndSphere) {
  Scene s(R"(
{"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "point", "id": "F", "at": [2, 2, 2]}
{"op": "cuboid", "id": "box", "corner": "O", "opposite": "F"}
{"op": "sphere", "id": "ball", "center": "O", "radius": 1.0}
)");
  s.apply(R"({"op": "intersection", "id": "i", "of": ["box", "ball"]})");
  s.apply(R"({"op": "union", "id": "u", "of": ["box", "ball"]})");
  s.apply(R"({"op": "difference", "id": "d", "of": ["box", "ball"]})");
  // The box holds one octant of the ball.
  const double ball = 4 * kPi / 3;
  EXPECT_TRUE(near_relative(s.num("i", "volume"), ball / 8, 1e-7));
  EXPECT_TRUE(near_relative(s.num("u", "volume"), 8 + ball - ball / 8, 1e-7));
  EXPECT_TRUE(near_relative(s.num("d", "volume"), 8 - ball / 8, 1e-7));
}

TEST(Slices, BoxCrossSections) {
  Scene s(R"(
{"op": "point", "id": "O", "at": [0, 0, 0]}
{"op": "point", "id": "F", "at": [2, 3, 4]}
{"op": "cuboid", "id": "box", "corner": "O", "opposite": "F"}
{"op": "point", "id": "H0", "at": [0, 0, 1]}
{"op": "point", "id": "H1", "at": [1, 0, 1]}
{"op": "point", "id": "H2", "at": [0, 1, 1]}
{"op": "plane", "id": "level", "through": ["H0", "H1", "H2"]}
{"op": "point", "id": "D1", "at": [1, 1, 0]}
{"op": "point", "id": "D2", "at": [0, 0, 1]}
{"op": "plane", "id": "diagonal", "through": ["O", "D1", "D2"]}
{"op": "slice", "id": "s1", "object": "box", "plane": "level"}
{"op": "slice", "id": "s2", "object": "box", "plane": "diagonal"}
{"op": "area", "id": "a1", "of": "s1"}
)");
  EXPECT_TRUE(near_relative(s.num("s1", "area"), 6.0, 1e-9));
  EXPECT_TRUE(near_relative(s.value("a1"), 6.0, 1e-9));
  // The plane x = y cuts the rectangle 2 sqrt 2 by 4.
  EXPECT_TRUE(near_relative(s.num("s2", "area"), 8 * std::sqrt(2.0), 1e-9));
  // The slice follows the plane.
  s.apply(R"({"op": "move", "id": "H0", "to": [0, 0, 3]})");
  s.apply(R"({"op": "move", "id": "H1", "to": [1, 0, 3]})");
  s.apply(R"({"op": "move", "id": "H2", "to": [0, 1, 3]})");
  EXPECT_TRUE(near_relative(s.num("s1", "area"), 6.0, 1e-9));
  s.apply(R"({"op": "move", "id": "H0", "to": [0, 0, 5]})");
  s.apply(R"({"op": "move", "id": "H1", "to": [1, 0, 5]})");
  s.apply(R"({"op": "move", "id": "H2", "to": [0, 1, 5]})");
  EXPECT_FALSE(s.defined("s1"));
}

// ---- editing a helix ----

TEST(HelixEditing, SetParameterHeightAndAngleLiveAndUndoRestoresTheHash) {
  const double r = 2.0;
  Scene s(std::string(kZAxis) + R"(
{"op": "point", "id": "Q", "at": [2, 0, 0]}
{"op": "helix", "id": "h", "axis": "ax", "point": "Q", "parameter": 0.5, "angle": 720}
{"op": "point_on", "id": "P", "object": "h", "t": 1.0}
{"op": "curvature", "id": "k", "curve": "h", "point": "P"}
{"op": "torsion", "id": "w", "curve": "h", "point": "P"}
{"op": "length", "id": "L", "of": "h"}
)");
  auto expect_helix = [&](double c, double degrees) {
    const double w = r * r + c * c;
    EXPECT_TRUE(near_relative(s.value("k"), r / w, 1e-12));
    EXPECT_TRUE(near_relative(s.value("w"), c / w, 1e-12));
    EXPECT_TRUE(near_relative(s.value("L"), degrees * kPi / 180 * std::sqrt(w), 1e-12));
    // The glued point keeps its parameter and moves with the helix.
    EXPECT_VEC_NEAR(s.point("P"), Vec3(r * std::cos(1.0), r * std::sin(1.0), c), 1e-12);
  };
  std::vector<std::string> hashes{s.hash()};
  expect_helix(0.5, 720);
  s.apply(R"({"op": "set", "id": "h", "parameter": 1.0})");
  hashes.push_back(s.hash());
  expect_helix(1.0, 720);
  s.c.apply(json{{"op", "set"}, {"id", "h"}, {"height", 2 * kPi * -0.25}});
  hashes.push_back(s.hash());
  expect_helix(-0.25, 720);  // now left-handed: negative torsion
  EXPECT_LT(s.value("w"), 0.0);
  s.apply(R"({"op": "set", "id": "h", "angle": 270})");
  hashes.push_back(s.hash());
  expect_helix(-0.25, 270);
  for (std::size_t i = 1; i < hashes.size(); ++i) EXPECT_NE(hashes[i], hashes[i - 1]);

  s.apply(R"({"op": "undo"})");
  EXPECT_EQ(s.hash(), hashes[2]);
  expect_helix(-0.25, 720);
  s.apply(R"({"op": "undo"})");
  EXPECT_EQ(s.hash(), hashes[1]);
  expect_helix(1.0, 720);
  s.apply(R"({"op": "undo"})");
  EXPECT_EQ(s.hash(), hashes[0]);
  expect_helix(0.5, 720);
  s.apply(R"({"op": "redo"})");
  EXPECT_EQ(s.hash(), hashes[1]);
  s.apply(R"({"op": "redo"})");
  s.apply(R"({"op": "redo"})");
  EXPECT_EQ(s.hash(), hashes[3]);
}

// ---- branch following ----

TEST(BranchContinuity, LineSphereIntersectionFollowsItsBranchWhenTheOrderingSwaps) {
  // A line through (almost) the centre of the unit sphere turns from 40 to 140
  // degrees in 20 steps (each of its two points moved separately). The two
  // parts swap their x ordering at 90 degrees; `intersect` with index 1 must
  // stay on its part, moving a little each time, never jumping to the other.
  auto end = [](double degrees, double sign) {
    const double a = degrees * kPi / 180;
    return Vec3(sign * 2 * std::cos(a), sign * 2 * std::sin(a), 0.05);
  };
  Scene s;
  add_point(s, "O", Vec3(0, 0, 0));
  s.apply(R"({"op": "sphere", "id": "ball", "center": "O", "radius": 1.0})");
  add_point(s, "A", end(40, -1));
  add_point(s, "B", end(40, 1));
  s.apply(R"({"op": "line", "id": "l", "through": ["A", "B"]})");
  s.apply(R"({"op": "intersect", "id": "x", "of": ["l", "ball"], "index": 1})");
  s.apply(R"({"op": "intersect", "id": "y", "of": ["l", "ball"], "index": 0})");
  Vec3 previous = s.point("x");
  // Index 1 of the x-ordered parts: the one with the larger x, on B's side.
  EXPECT_GT(previous.x(), 0.0);
  EXPECT_GT(previous.dot(end(40, 1)), 0.0);
  double largest_step = 0;
  for (int step = 1; step <= 20; ++step) {
    const double degrees = 40 + 5 * step;
    for (const auto& [id, sign] : {std::pair{"A", -1.0}, std::pair{"B", 1.0}}) {
      s.c.apply(json{{"op", "move"}, {"id", id}, {"to", at(end(degrees, sign))}});
      ASSERT_TRUE(s.defined("x")) << s.reason("x");
      const Vec3 now = s.point("x");
      const double moved = (now - previous).norm();
      largest_step = std::max(largest_step, moved);
      // A 5 degree turn moves a point of the unit sphere by ~0.09 (up to 0.13
      // when one end of the line moves alone); the other branch is ~2 away.
      EXPECT_LT(moved, 0.3) << "step " << step << " (" << id << "): jumped from ["
                             << previous.transpose() << "] to [" << now.transpose() << "]";
      EXPECT_NEAR(now.norm(), 1.0, 1e-12);
      EXPECT_GT((now - s.point("y")).norm(), 1.5) << "both objects on one branch";
      previous = now;
    }
  }
  // It ends on B's side, where x < 0 now: in the new ordering it would be index 0.
  EXPECT_LT(previous.x(), 0.0);
  EXPECT_GT(previous.dot(end(140, 1)), 0.0);
  EXPECT_GT(s.point("y").x(), 0.0);
  std::cout << "[ branch   ] largest step of the followed part: " << largest_step << "\n";
}

}  // namespace
}  // namespace c3d::test
