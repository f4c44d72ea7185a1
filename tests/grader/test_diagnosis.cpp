// Mistake diagnosis: the notes for the confusions of each concept (the
// bundled exercises cover the others: Meusnier point, rectifying plane,
// another point, left-handed, rotation for translation and back).
#include <gtest/gtest.h>

#include "grader_test_support.h"

namespace c3d::grader {
namespace {

/// Grades an answer against a one-task exercise on the helix of the test exercise.
std::string note_for(const nlohmann::json& expect, const std::vector<std::string>& answer,
                     TaskStatus want = TaskStatus::Wrong) {
  auto doc = test::helix_exercise_json();
  doc["tasks"] = nlohmann::json::array({{{"name", "task"}, {"expect", expect}}});
  const auto prep = prepare_exercise(parse_exercise(doc));
  test::TempDir dir;
  const auto r = grade_session(prep, test::make_session(dir, prep.exercise, "s", answer));
  EXPECT_TRUE(r.graded) << r.error;
  if (r.tasks.empty()) return "";
  EXPECT_EQ(r.tasks[0].status, want) << r.tasks[0].note;
  return r.tasks[0].note;
}

const nlohmann::json kTangent = {{"op", "tangent"}, {"curve", "h"}, {"point", "P"}};

TEST(Diagnosis, BinormalLineForTheTangent) {
  EXPECT_EQ(note_for(kTangent, {R"({"op": "curvature_plane", "id": "S", "curve": "h", "point": "P"})",
                                R"({"op": "line_normal_to_plane", "id": "b", "plane": "S", "point": "P"})"}),
            "this is the binormal at P, not the tangent");
}

TEST(Diagnosis, PrincipalNormalForTheTangent) {
  EXPECT_EQ(note_for(kTangent, {R"({"op": "curvature_center", "id": "M", "curve": "h", "point": "P"})",
                                R"({"op": "line", "id": "n", "through": ["P", "M"]})"}),
            "this is the principal normal at P (the line through it and the curvature centre), not the tangent");
}

TEST(Diagnosis, NormalPlaneForTheCurvaturePlane) {
  EXPECT_EQ(note_for({{"op", "curvature_plane"}, {"curve", "h"}, {"point", "P"}},
                     {R"({"op": "normal_plane", "id": "S", "curve": "h", "point": "P"})"}),
            "this is the normal plane at P, not the curvature (osculating) plane");
}

TEST(Diagnosis, CurvatureForTheRadiusOfCurvature) {
  EXPECT_EQ(note_for({{"op", "curvature_radius"}, {"curve", "h"}, {"point", "P"}},
                     {R"({"op": "curvature", "id": "k", "curve": "h", "point": "P"})"}),
            "this is the curvature at P, not the radius of curvature");
}

TEST(Diagnosis, TranslationForAHelicalSweep) {
  // The reference sweeps a circle k made by helper commands; the student makes
  // the same circle and translates it along the axis instead.
  const nlohmann::json expect = nlohmann::json::array(
      {{{"op", "point"}, {"id", "C"}, {"at", {1, 0.3, 0}}},
       {{"op", "circle"}, {"id", "k"}, {"center", "Q"}, {"point", "C"}, {"plane_point", "A"}},
       {{"op", "helical_sweep"}, {"axis", "ax"}, {"profile", "k"}, {"parameter", 0.08}, {"angle", 360}}});
  EXPECT_EQ(note_for(expect, {R"({"op": "point", "id": "C", "at": [1, 0.3, 0]})",
                              R"({"op": "circle", "id": "k", "center": "Q", "point": "C", "plane_point": "A"})",
                              R"({"op": "general_sweep", "id": "g", "path": "ax", "profiles": ["k"]})"}),
            "this is a translation sweep of the profile along the axis, not a rotation about it");
}

TEST(Diagnosis, ObjectsThatAreNoKnownConfusionNameTheirWorstField) {
  const std::string note = note_for(kTangent, {R"({"op": "point", "id": "X", "at": [5, 5, 5]})",
                                               R"({"op": "line", "id": "l", "through": ["A", "X"]})"});
  EXPECT_EQ(note.rfind("none of the known confusions; its ", 0), 0u) << note;
}

}  // namespace
}  // namespace c3d::grader
