// Grading sessions of the helix exercise: each outcome, the judged object and
// its command, errors, trials, drag states, fields tasks, given points the
// student moved or deleted, and determinism of trials.
#include <gtest/gtest.h>

#include "c3d/grader/grading.h"
#include "c3d/grader/result_output.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

class Grading : public ::testing::Test {
 protected:
  Grading() : prep(prepare_exercise(parse_exercise(test::helix_exercise_json()))) {}
  SessionResult grade(const std::string& name, const std::vector<std::string>& answer) {
    return grade_session(prep, test::make_session(dir, prep.exercise, name, answer));
  }
  test::TempDir dir;
  PreparedExercise prep;
};

TEST_F(Grading, ConstructedAnswersAreCorrectInEveryTrialAndEarnTheirPoints) {
  const auto r = grade("ann", {R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})",
                               R"({"op": "tangent", "id": "t", "curve": "h", "point": "P"})",
                               R"({"op": "curvature_radius", "id": "rho", "curve": "h", "point": "P"})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.student, "ann");
  ASSERT_EQ(r.tasks.size(), 3u);
  for (const auto& t : r.tasks) EXPECT_EQ(t.status, TaskStatus::Correct) << t.name << ": " << t.note;
  EXPECT_EQ(r.tasks[0].object_id, "k");
  EXPECT_EQ(r.tasks[0].command["op"], "curvature_circle");
  EXPECT_EQ(r.tasks[0].trials, 8);
  EXPECT_EQ(r.tasks[0].trials_held, 8);
  EXPECT_EQ(r.tasks[2].trials, 0);  // fields: the given position only
  EXPECT_DOUBLE_EQ(r.score, 20);
  EXPECT_LT(r.tasks[0].error, 1e-9);
}

TEST_F(Grading, AnAnswerPlacedByEyeIsStatic) {
  // The curvature circle of this helix at P = (0, 1, pi/8): centre (0, -0.0625, pi/8)... radius 1.0625 in
  // the plane of t and n; placed through three free points on it.
  const auto ref = std::get<CircleValue>(*prep.given_references[0]);
  const Vec3 u = ref.x_axis, v = ref.normal.cross(u);
  std::vector<std::string> answer;
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = ref.center + ref.radius * (std::cos(2.0 * i) * u + std::sin(2.0 * i) * v);
    std::string id = "K";
    id += std::to_string(i);  // (GCC 12 warns falsely about "K" + std::to_string(i))
    answer.push_back(nlohmann::json({{"op", "point"}, {"id", id}, {"at", {p.x(), p.y(), p.z()}}}).dump());
  }
  answer.push_back(R"({"op": "circle", "id": "k", "through": ["K0", "K1", "K2"]})");
  const auto r = grade("bob", answer);
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Static);
  EXPECT_EQ(r.tasks[0].object_id, "k");
  EXPECT_LT(r.tasks[0].trials_held, r.tasks[0].trials);
  EXPECT_NE(r.tasks[0].note.find("placed, not constructed"), std::string::npos) << r.tasks[0].note;
  EXPECT_EQ(r.tasks[1].status, TaskStatus::Missing);
  EXPECT_DOUBLE_EQ(r.score, 0);
}

TEST_F(Grading, AWrongObjectOfTheKindIsJudgedWithItsErrorAndMissingWhenNoneOfTheKind) {
  const auto r = grade("cem", {R"({"op": "point_on", "id": "R", "object": "h", "near": [-1, 0, 0.785]})",
                               R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "R"})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Wrong);
  EXPECT_EQ(r.tasks[0].object_id, "k");
  EXPECT_GT(r.tasks[0].error, 0.1);
  EXPECT_EQ(r.tasks[0].trials_held, 0);
  EXPECT_NE(r.tasks[0].note.find("at another point of the curve"), std::string::npos) << r.tasks[0].note;
  EXPECT_EQ(r.tasks[1].status, TaskStatus::Missing);
  EXPECT_EQ(r.tasks[1].note, "no line among the student's objects");
  EXPECT_EQ(r.tasks[2].status, TaskStatus::Missing);
}

TEST_F(Grading, GivenObjectsAreNotTheStudentsAnswers) {
  // ax is a line: it must not count for the tangent task.
  const auto r = grade("dan", {});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[1].status, TaskStatus::Missing);
}

TEST_F(Grading, GivenPointsTheStudentLeftElsewhereAreMovedBackToTheGivenPosition) {
  const auto r = grade("eve", {R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})",
                               R"({"op": "move", "id": "P", "to": [-1, 0, 0.785]})",
                               R"({"op": "move", "id": "Q", "to": [1.1, 0, 0]})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Correct) << r.tasks[0].note;
}

TEST_F(Grading, ADeletedGivenPointIsAWarningAndTheAnswerCannotFollow) {
  const auto r = grade("fay", {R"({"op": "point", "id": "Z", "at": [3, 3, 3]})", R"({"op": "delete", "id": "Q"})"});
  ASSERT_TRUE(r.graded) << r.error;
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("'Q' is no longer in the session"), std::string::npos) << r.warnings[0];
}

TEST_F(Grading, DragStatesAlongTheStudentsDragsAreChecked) {
  const auto r = grade("gus", {R"({"op": "curvature_circle", "id": "k", "curve": "h", "point": "P"})",
                               R"({"op": "move", "id": "P", "to": [-0.5, 0.87, 0.52], "drag": "pen0:1"})",
                               R"({"op": "move", "id": "Q", "to": [1.1, 0, 0], "drag": "pen0:2"})",
                               R"({"op": "move", "id": "Q", "to": [1.2, 0.1, 0], "drag": "pen0:2"})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Correct);
  EXPECT_EQ(r.tasks[0].drag_states, 3);
  EXPECT_EQ(r.tasks[0].drag_held, 3);
}

TEST_F(Grading, AConstructionRightOnlyAtTheEndIsStaticWithTheFirstFailingDragState) {
  // A circle through free points, fitted again by hand after each drag would be
  // caught by the trials anyway; here the circle is built on a copy of the helix
  // (its own axis points), which slides with P in the trials (same helix) but
  // stays behind while the student drags A.
  const auto r = grade("hal", {R"({"op": "point", "id": "A2", "at": [0, 0, 0]})",
                               R"({"op": "point", "id": "B2", "at": [0, 0, 1]})",
                               R"({"op": "line", "id": "ax2", "through": ["A2", "B2"]})",
                               R"({"op": "helix", "id": "h2", "axis": "ax2", "point": "Q", "parameter": 0.25, "angle": 720})",
                               R"({"op": "curvature_circle", "id": "k", "curve": "h2", "point": "P"})",
                               R"({"op": "move", "id": "A", "to": [0.2, 0, 0], "drag": "pen0:1"})",
                               R"({"op": "move", "id": "A", "to": [0.3, 0, 0], "drag": "pen0:1"})",
                               R"({"op": "move", "id": "A", "to": [0, 0, 0], "drag": "pen0:1"})"});
  ASSERT_TRUE(r.graded) << r.error;
  const auto& t = r.tasks[0];
  EXPECT_EQ(t.status, TaskStatus::Static) << t.note;
  EXPECT_EQ(t.trials_held, t.trials);
  EXPECT_EQ(t.drag_states, 3);
  EXPECT_EQ(t.drag_held, 1);
  ASSERT_TRUE(t.drag_failure.has_value());
  EXPECT_EQ(t.drag_failure->moved, "A");
  EXPECT_EQ(t.drag_failure->seq, 12);
  EXPECT_NE(t.note.find("right only at the end"), std::string::npos) << t.note;
}

TEST_F(Grading, FieldsTaskComparesTheWorkedOutValueOnly) {
  const auto r = grade("ivy", {R"({"op": "curvature", "id": "kap", "curve": "h", "point": "P"})"});
  ASSERT_TRUE(r.graded);
  EXPECT_EQ(r.tasks[2].status, TaskStatus::Wrong);
  EXPECT_NE(r.tasks[2].note.find("reciprocal"), std::string::npos) << r.tasks[2].note;
}

TEST(GradingTrials, TheSameSeedGivesTheSameTrialsAndAnotherSeedOthers) {
  auto doc = test::helix_exercise_json();
  const auto a = prepare_exercise(parse_exercise(doc));
  const auto b = prepare_exercise(parse_exercise(doc));
  doc["seed"] = 2;
  const auto c = prepare_exercise(parse_exercise(doc));
  ASSERT_EQ(a.trials.size(), 8u);
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    ASSERT_EQ(a.trials[i].positions.size(), b.trials[i].positions.size());
    for (std::size_t k = 0; k < a.trials[i].positions.size(); ++k)
      EXPECT_EQ(a.trials[i].positions[k].second, b.trials[i].positions[k].second);
  }
  auto q_of = [](const Trial& t) {
    for (const auto& [id, pos] : t.positions)
      if (id == "Q") return pos;
    return Vec3(Vec3::Zero());
  };
  EXPECT_NE(q_of(a.trials[0]), q_of(c.trials[0]));
}

TEST(GradingTrials, VariedPointsStayWithinTheirDistanceAndGluedPointsOnTheirCurve) {
  const auto prep = prepare_exercise(parse_exercise(test::helix_exercise_json()));
  const Vec3 q0(1, 0, 0);
  for (const auto& trial : prep.trials) {
    Vec3 q = Vec3::Zero(), p = Vec3::Zero();
    for (const auto& [id, pos] : trial.positions) {
      if (id == "Q") q = pos;
      if (id == "P") p = pos;
    }
    EXPECT_LE((q - q0).norm(), 0.2 + 1e-12);
    // P lies on the helix about the z axis through the moved Q: its distance
    // from the axis is Q's.
    EXPECT_NEAR(std::hypot(p.x(), p.y()), std::hypot(q.x(), q.y()), 1e-6);
  }
}

}  // namespace
}  // namespace c3d::grader
