// An exercise that ships a user tool and forbids the operation the tool is
// made of: a task asking for the tool's output is graded like a built-in
// step (correct when the tool or an equivalent construction is used, static
// when placed), and each use of the forbidden operation is reported.
#include <gtest/gtest.h>

#include "c3d/grader/grading.h"
#include "c3d/grader/result_output.h"
#include "../grader/grader_test_support.h"

namespace c3d::grader {
namespace {

nlohmann::json tool_exercise_json() {
  return nlohmann::json::parse(R"({
    "exercise": "bisector-tool", "title": "the bisecting plane, with a tool",
    "given": [
      {"op": "point", "id": "A", "at": [0, 0, 0]}, {"op": "point", "id": "B", "at": [2, 1, 0]},
      {"op": "define_tool", "name": "bisector",
       "inputs": [{"id": "P", "kind": "point"}, {"id": "Q", "kind": "point"}],
       "steps": [{"op": "midpoint", "id": "m", "of": ["P", "Q"]},
                 {"op": "line", "id": "pq", "through": ["P", "Q"]},
                 {"op": "plane_normal_to_line", "id": "s", "line": "pq", "point": "m"}],
       "outputs": ["s"]},
      {"op": "point", "id": "C", "at": [1, 3, 1]}
    ],
    "forbid": ["symmetry_plane"],
    "tasks": [{"name": "plane bisecting A C", "points": 10, "expect": [{"op": "bisector", "P": "A", "Q": "C"}]}],
    "vary": [{"id": "A", "within": 0.5}, {"id": "C", "within": 0.5}],
    "trials": 6, "seed": 3
  })");
}

class ToolExercise : public ::testing::Test {
 protected:
  ToolExercise() : prep(prepare_exercise(parse_exercise(tool_exercise_json()))) {}
  SessionResult grade(const std::string& name, const std::vector<std::string>& answer) {
    return grade_session(prep, test::make_session(dir, prep.exercise, name, answer));
  }
  test::TempDir dir;
  PreparedExercise prep;
};

TEST_F(ToolExercise, TheShippedToolIsDefinedAndItsOutputIsTheReference) {
  EXPECT_EQ(prep.exercise.given_ids, (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(prep.exercise.forbidden_ops, std::vector<std::string>{"symmetry_plane"});
  EXPECT_EQ(prep.exercise.tasks[0].kind, Kind::Plane);
}

TEST_F(ToolExercise, UsingTheToolIsCorrectAndNotForbidden) {
  const auto r = grade("ann", {R"({"op": "bisector", "id": "s", "P": "A", "Q": "C"})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_TRUE(r.forbidden.empty());
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Correct) << r.tasks[0].note;
  EXPECT_EQ(r.tasks[0].object_id, "s");
  EXPECT_EQ(r.tasks[0].command["op"], "bisector");
  EXPECT_EQ(r.tasks[0].trials_held, 6);
  EXPECT_DOUBLE_EQ(r.score, 10);
}

TEST_F(ToolExercise, AToolTheStudentDefinesIsGradedLikeItsSteps) {
  const auto r = grade("cem", {R"({"op": "midpoint", "id": "m", "of": ["A", "B"]})",
                               R"({"op": "line", "id": "l", "through": ["A", "B"]})",
                               R"({"op": "plane_normal_to_line", "id": "p", "line": "l", "point": "m"})",
                               R"({"op": "define_tool", "name": "mine", "inputs": ["A", "B"], "outputs": ["p"]})",
                               R"({"op": "mine", "id": "q", "A": "A", "B": "C"})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Correct) << r.tasks[0].note;
  EXPECT_EQ(r.tasks[0].object_id, "q");
  EXPECT_EQ(r.tasks[0].command["op"], "mine");
}

TEST_F(ToolExercise, TheForbiddenOperationIsReportedWithItsCommand) {
  const auto r = grade("bob", {R"({"op": "symmetry_plane", "id": "s", "of": ["A", "C"]})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Correct);
  ASSERT_EQ(r.forbidden.size(), 1u);
  EXPECT_EQ(r.forbidden[0], "command 5 uses 'symmetry_plane', which this exercise forbids");
  const std::string text = results_to_text(prep.exercise, {r});
  EXPECT_NE(text.find("forbidden: command 5 uses 'symmetry_plane'"), std::string::npos) << text;
  EXPECT_EQ(session_to_json(r)["forbidden"][0], r.forbidden[0]);
}

TEST_F(ToolExercise, APlaneThroughFreePointsIsStatic) {
  const auto r = grade("dan", {R"({"op": "point", "id": "u", "at": [0.5, 1.5, 0.5]})",
                               R"({"op": "point", "id": "v", "at": [1.5, 1.5, -0.5]})",
                               R"({"op": "point", "id": "w", "at": [2.5, 1, 0]})",
                               R"({"op": "plane", "id": "p", "through": ["u", "v", "w"]})"});
  ASSERT_TRUE(r.graded) << r.error;
  EXPECT_EQ(r.tasks[0].status, TaskStatus::Static) << r.tasks[0].note;
}

TEST(ToolExerciseFile, AForbiddenNameThatIsNoOperationOrToolIsAnError) {
  auto doc = tool_exercise_json();
  doc["forbid"] = {"bisector", "no_such_op"};
  try {
    parse_exercise(doc);
    ADD_FAILURE() << "accepted";
  } catch (const ExerciseError& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_op' is neither an operation nor a tool"), std::string::npos)
        << e.what();
  }
  doc["forbid"] = {"bisector"};
  EXPECT_EQ(parse_exercise(doc).forbidden_ops, std::vector<std::string>{"bisector"});
}

}  // namespace
}  // namespace c3d::grader
