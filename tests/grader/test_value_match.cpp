// Matching per exercise.md: same kind, fields within |a-b| <= abs or
// <= rel*|b|, directions and normals up to sign, lines and planes as point sets.
#include <gtest/gtest.h>

#include "c3d/grader/value_match.h"

namespace c3d::grader {
namespace {

const Tolerance kTol{1e-3, 1e-3};

TEST(ValueMatch, PointWithinAbsoluteToleranceMatchesAndBeyondDoesNot) {
  EXPECT_TRUE(match_values(PointValue{{0.0009, 0, 0}}, PointValue{{0, 0, 0}}, kTol).matches);
  const auto m = match_values(PointValue{{0.002, 0, 0}}, PointValue{{0, 0, 0}}, kTol);
  EXPECT_FALSE(m.matches);
  EXPECT_EQ(m.worst_field, "point");
  EXPECT_NEAR(m.error, 0.002, 1e-15);
}

TEST(ValueMatch, RelativeToleranceScalesWithTheReference) {
  // |a - b| = 0.05 <= 1e-3 * 100.
  EXPECT_TRUE(match_values(ScalarValue{100.05}, ScalarValue{100}, kTol).matches);
  EXPECT_FALSE(match_values(ScalarValue{100.2}, ScalarValue{100}, kTol).matches);
}

TEST(ValueMatch, LineDirectionUpToSignAndAnyPointOfTheLine) {
  LineValue ref{{0, 0, 0}, {1, 0, 0}, std::nullopt};
  LineValue reversed{{5, 0, 0}, {-1, 0, 0}, std::nullopt};
  EXPECT_TRUE(match_values(reversed, ref, kTol).matches);
  LineValue parallel{{5, 0.01, 0}, {1, 0, 0}, std::nullopt};
  const auto m = match_values(parallel, ref, kTol);
  EXPECT_FALSE(m.matches);
  EXPECT_EQ(m.worst_field, "point");
  EXPECT_NEAR(m.error, 0.01, 1e-12);
}

TEST(ValueMatch, PlaneNormalUpToSignAndPointInThePlane) {
  PlaneValue ref{{0, 0, 1}, {0, 0, 1}};
  EXPECT_TRUE(match_values(PlaneValue{{3, -2, 1}, {0, 0, -1}}, ref, kTol).matches);
  EXPECT_FALSE(match_values(PlaneValue{{0, 0, 1}, {0, 1, 0}}, ref, kTol).matches);
}

TEST(ValueMatch, CircleNormalUpToSignRadiusCompared) {
  CircleValue ref{{1, 2, 3}, {0, 0, 1}, {1, 0, 0}, 2};
  EXPECT_TRUE(match_values(CircleValue{{1, 2, 3}, {0, 0, -1}, {0, 1, 0}, 2.0005}, ref, kTol).matches);
  const auto m = match_values(CircleValue{{1, 2, 3}, {0, 0, 1}, {1, 0, 0}, 2.5}, ref, kTol);
  EXPECT_FALSE(m.matches);
  EXPECT_EQ(m.worst_field, "radius");
  EXPECT_NEAR(m.error, 0.5, 1e-15);
}

TEST(ValueMatch, DifferentKindsNeverMatch) {
  const auto m = match_values(PointValue{{0, 0, 0}}, ScalarValue{0}, kTol);
  EXPECT_FALSE(m.matches);
  EXPECT_EQ(m.mismatch, "a point, not a scalar");
}

TEST(ValueMatch, CurvaturesOfTheOppositeNormalMatchWithSwappedNegatedValues) {
  CurvaturesValue ref{{0, 0, 0}, 2, -1, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, -2, 0.5, "hyperbolic"};
  CurvaturesValue flipped{{0, 0, 0}, 1, -2, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, -2, -0.5, "hyperbolic"};
  EXPECT_TRUE(match_values(flipped, ref, kTol).matches);
  CurvaturesValue other = ref;
  other.k1 = 2.1;
  EXPECT_FALSE(match_values(other, ref, kTol).matches);
}

TEST(ValueMatch, FrameVectorsUpToSign) {
  FrameValue ref{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.5, 0.1};
  FrameValue reversed{{0, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, -1}, 0.5, 0.1};
  EXPECT_TRUE(match_values(reversed, ref, kTol).matches);
  FrameValue torsion = ref;
  torsion.torsion = -0.1;
  EXPECT_EQ(match_values(torsion, ref, kTol).worst_field, "torsion");
}

TEST(ValueMatch, FieldsCompareOnlyTheGivenFields) {
  CircleValue c{{1, 2, 3}, {0, 0, 1}, {1, 0, 0}, 4.25};
  EXPECT_TRUE(match_fields(c, Kind::Circle, {{"radius", 4.25}}, kTol).matches);
  EXPECT_FALSE(match_fields(c, Kind::Circle, {{"radius", 4.5}}, kTol).matches);
  EXPECT_TRUE(match_fields(c, Kind::Circle, {{"normal", {0, 0, -2}}}, kTol).matches);  // up to sign, normalized
  EXPECT_THROW(match_fields(c, Kind::Circle, {{"volume", 1}}, kTol), ExerciseError);
}

}  // namespace
}  // namespace c3d::grader
