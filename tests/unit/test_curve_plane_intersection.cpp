// A curve against a plane, from the curve's own jets: every crossing of a
// helix (closed forms sigma = k pi and sigma = h / c), a circle touching a
// plane, a circle in its own plane, and the point following its branch when
// the plane moves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_helpers.h"

namespace c3d::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 1.5, kPitch = 0.25;  // helix about z: (r cos s, r sin s, c s)

const char* const kHelix = R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0, 0, 1]}
{"op": "line", "id": "ax", "through": ["A", "B"]}
{"op": "point", "id": "P", "at": [1.5, 0, 0]}
{"op": "helix", "id": "h", "axis": "ax", "point": "P", "parameter": 0.25, "angle": 720}
)";

Vec3 helix_point(double sigma) {
  return {kRadius * std::cos(sigma), kRadius * std::sin(sigma), kPitch * sigma};
}

TEST(CurvePlaneIntersection, AHelixCrossesAPlaneThroughItsAxisAtEveryHalfTurn) {
  Scene s(std::string(kHelix) + R"(
{"op": "point", "id": "Q", "at": [1, 0, 1]}
{"op": "plane", "id": "xz", "through": ["A", "B", "Q"]})");
  // sigma = 0, pi, 2 pi, 3 pi, 4 pi, ordered by (x, y, z).
  const std::vector<double> sigmas{kPi, 3 * kPi, 0, 2 * kPi, 4 * kPi};
  for (int i = 0; i < 6; ++i)
    s.c.apply(nlohmann::json{{"op", "intersect"}, {"id", "X" + std::to_string(i)}, {"of", {"h", "xz"}}, {"index", i}});
  for (int i = 0; i < 5; ++i) {
    const std::string id = "X" + std::to_string(i);
    ASSERT_TRUE(s.defined(id)) << s.reason(id);
    EXPECT_LT((s.point(id) - helix_point(sigmas[i])).norm(), 1e-14) << id;
  }
  // Six parts would make index 5 the first again (modulo).
  EXPECT_LT((s.point("X5") - s.point("X0")).norm(), 1e-15);
}

TEST(CurvePlaneIntersection, AHelixMeetsAHorizontalPlaneOnceAtSigmaHOverC) {
  Scene s(std::string(kHelix) + R"(
{"op": "point", "id": "H0", "at": [0, 0, 1.9]}
{"op": "point", "id": "H1", "at": [1, 0, 1.9]}
{"op": "point", "id": "H2", "at": [0, 1, 1.9]}
{"op": "plane", "id": "top", "through": ["H0", "H1", "H2"]}
{"op": "intersect", "id": "X", "of": ["h", "top"]})");
  ASSERT_TRUE(s.defined("X")) << s.reason("X");
  EXPECT_LT((s.point("X") - helix_point(1.9 / kPitch)).norm(), 1e-14);
  // Moving the plane up moves the point along the helix (its branch).
  s.c.apply(R"({"op": "move", "id": "H0", "to": [0, 0, 2.2]})"_json);
  s.c.apply(R"({"op": "move", "id": "H1", "to": [1, 0, 2.2]})"_json);
  s.c.apply(R"({"op": "move", "id": "H2", "to": [0, 1, 2.2]})"_json);
  ASSERT_TRUE(s.defined("X")) << s.reason("X");
  EXPECT_LT((s.point("X") - helix_point(2.2 / kPitch)).norm(), 1e-14);
  // Above the helix's end (c * 4 pi = 3.14) there is nothing.
  for (const char* id : {"H0", "H1", "H2"}) {
    const Vec3 p = s.point(id);
    s.c.apply(nlohmann::json{{"op", "move"}, {"id", id}, {"to", {p.x(), p.y(), 3.5}}});
  }
  EXPECT_FALSE(s.defined("X"));
  EXPECT_NE(s.reason("X").find("do not meet"), std::string::npos) << s.reason("X");
}

TEST(CurvePlaneIntersection, ACircleTouchingAPlaneMeetsItAtOnePoint) {
  Scene s(R"({"op": "point", "id": "C", "at": [0.3, 0, 1]}
{"op": "point", "id": "Cp", "at": [0.3, 0, 0]}
{"op": "point", "id": "Cq", "at": [1.3, 0, 1]}
{"op": "circle", "id": "k", "center": "C", "point": "Cp", "plane_point": "Cq"}
{"op": "point", "id": "G0", "at": [0, 0, 0]}
{"op": "point", "id": "G1", "at": [1, 0, 0]}
{"op": "point", "id": "G2", "at": [0, 1, 0]}
{"op": "plane", "id": "ground", "through": ["G0", "G1", "G2"]}
{"op": "intersect", "id": "T", "of": ["k", "ground"]}
{"op": "intersect", "id": "T1", "of": ["ground", "k"], "index": 1})");
  ASSERT_TRUE(s.defined("T")) << s.reason("T");
  EXPECT_LT((s.point("T") - Vec3(0.3, 0, 0)).norm(), 1e-12);
  EXPECT_LT((s.point("T1") - s.point("T")).norm(), 1e-15);  // one part only
}

TEST(CurvePlaneIntersection, ACircleInThePlaneIsItsOwnIntersection) {
  Scene s(R"({"op": "point", "id": "G0", "at": [0, 0, 0]}
{"op": "point", "id": "G1", "at": [1, 0, 0]}
{"op": "point", "id": "G2", "at": [0, 1, 0]}
{"op": "plane", "id": "ground", "through": ["G0", "G1", "G2"]}
{"op": "circle", "id": "k", "center": "G0", "point": "G1", "plane_point": "G2"}
{"op": "intersect", "id": "I", "of": ["k", "ground"]})");
  ASSERT_TRUE(s.defined("I")) << s.reason("I");
  EXPECT_EQ(s.json("I")["kind"], "circle");
  EXPECT_NEAR(s.json("I")["radius"].get<double>(), 1.0, 1e-15);
}

}  // namespace
}  // namespace c3d::test
