// User tools (macros): defined by selecting inputs and outputs of a
// construction or by their steps, applied like an operation (expanded objects
// with derived ids, hidden intermediates), dragged, undone as one step, nested,
// restored from a checkpoint, and every bad definition or application rejected
// with the construction intact.
#include <gtest/gtest.h>

#include <string>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/errors.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::Scene;

/// Circumcentre of p, q, r by the closed form with a = p - r, b = q - r:
/// r + ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2).
Vec3 circumcenter(const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 a = p - r, b = q - r, n = a.cross(b);
  return r + (a.squaredNorm() * b - b.squaredNorm() * a).cross(n) / (2 * n.squaredNorm());
}

// The circumcentre of A, B, C as two symmetry planes cut with the plane ABC,
// saved as a tool, and three more points.
const std::string kConstruction = R"(
{"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [2, 0, 0]}
{"op": "point", "id": "C", "at": [0, 3, 1]}
{"op": "symmetry_plane", "id": "sab", "of": ["A", "B"]}
{"op": "symmetry_plane", "id": "sbc", "of": ["B", "C"]}
{"op": "plane", "id": "abc", "through": ["A", "B", "C"]}
{"op": "intersect", "id": "axis", "of": ["sab", "sbc"]}
{"op": "intersect", "id": "O", "of": ["axis", "abc"]}
)";
const std::string kDefine =
    R"({"op": "define_tool", "name": "circumcenter", "inputs": ["A", "B", "C"], "outputs": ["O"]})";
const std::string kMorePoints = R"(
{"op": "point", "id": "D", "at": [1, 1, 0]}
{"op": "point", "id": "E", "at": [4, 2, 0]}
{"op": "point", "id": "F", "at": [2, 5, 2]}
)";
const std::string kCircumcenterScene = kConstruction + kDefine + kMorePoints;

const char* kBisectorTool =
    R"({"op": "define_tool", "name": "bisector", "inputs": [{"id": "P", "kind": "point"}, {"id": "Q", "kind": "point"}],
        "steps": [{"op": "midpoint", "id": "m", "of": ["P", "Q"]},
                  {"op": "line", "id": "pq", "through": ["P", "Q"]},
                  {"op": "plane_normal_to_line", "id": "s", "line": "pq", "point": "m"}],
        "outputs": ["s"]})";

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

/// Expects `command` to be rejected with a message containing `text`, leaving
/// the construction (objects, tools, history) exactly as it was.
void expect_rejected(Scene& s, const std::string& command, const std::string& text) {
  const std::string before = s.hash();
  const std::size_t tools = s.c.tools().size(), undo = s.c.undo_position(), size = s.c.size();
  try {
    s.apply(command);
    ADD_FAILURE() << "accepted: " << command;
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.hash(), before);
  EXPECT_EQ(s.c.tools().size(), tools);
  EXPECT_EQ(s.c.undo_position(), undo);
  EXPECT_EQ(s.c.size(), size);
}

TEST(UserTools, ToolDefinedBySelectionBuildsTheOutputOnOtherInputs) {
  Scene s(kCircumcenterScene);
  ASSERT_NE(s.c.find_tool("circumcenter"), nullptr);
  const UserTool& t = *s.c.find_tool("circumcenter");
  ASSERT_EQ(t.inputs.size(), 3u);
  EXPECT_EQ(t.inputs[0].kind_names, std::vector<std::string>{"point"});
  EXPECT_EQ(t.steps.size(), 5u);  // sab, sbc, abc, axis, O
  const auto out = s.apply(R"({"op": "circumcenter", "id": "K", "A": "D", "B": "E", "C": "F"})");
  EXPECT_EQ(out.id, "K");
  EXPECT_EQ(out.ids, (std::vector<std::string>{"K_sab", "K_sbc", "K_abc", "K_axis", "K"}));
  expect_near(s.vec("K", "point"), circumcenter({1, 1, 0}, {4, 2, 0}, {2, 5, 2}), 1e-9);
  EXPECT_EQ(s.json("K")["op"], "intersect");
  EXPECT_EQ(s.json("K")["kind"], "point");
  EXPECT_TRUE(s.c.find("K")->definition.attributes.visible);
  EXPECT_FALSE(s.c.find("K_axis")->definition.attributes.visible);
  EXPECT_EQ(s.json("K_sab")["kind"], "plane");
}

TEST(UserTools, DraggingAnInputOfAnAppliedToolMovesItsOutput) {
  Scene s(kCircumcenterScene);
  s.apply(R"({"op": "circumcenter", "id": "K", "A": "D", "B": "E", "C": "F"})");
  s.apply(R"({"op": "move", "id": "E", "to": [5, -1, 3]})");
  expect_near(s.vec("K", "point"), circumcenter({1, 1, 0}, {5, -1, 3}, {2, 5, 2}), 1e-9);
  // Collinear inputs: the planes are parallel, the output undefined with a reason.
  s.apply(R"({"op": "move", "id": "E", "to": [3, 9, 4]})");
  EXPECT_FALSE(s.defined("K"));
  EXPECT_NE(s.reason("K").find("input"), std::string::npos) << s.reason("K");
  s.apply(R"({"op": "move", "id": "E", "to": [4, 2, 0]})");
  expect_near(s.vec("K", "point"), circumcenter({1, 1, 0}, {4, 2, 0}, {2, 5, 2}), 1e-9);
}

TEST(UserTools, AnApplicationIsOneUndoStep) {
  Scene s(kCircumcenterScene);
  const std::string before = s.hash();
  const std::size_t size = s.c.size();
  s.apply(R"({"op": "circumcenter", "A": "D", "B": "E", "C": "F"})");  // automatic id
  const std::string after = s.hash();
  EXPECT_EQ(s.c.size(), size + 5);
  ASSERT_TRUE(s.c.find("obj1"));
  EXPECT_TRUE(s.c.find("obj1_axis"));
  s.apply(R"({"op": "undo"})");
  EXPECT_EQ(s.hash(), before);
  EXPECT_EQ(s.c.size(), size);
  s.apply(R"({"op": "redo"})");
  EXPECT_EQ(s.hash(), after);
  // The tool itself is not an undo step: undoing past its definition keeps it.
  while (s.c.can_undo()) s.apply(R"({"op": "undo"})");
  EXPECT_NE(s.c.find_tool("circumcenter"), nullptr);
}

TEST(UserTools, StepsFormNestedToolsAndSeveralOutputs) {
  Scene s(R"(
{"op": "point", "id": "D", "at": [1, 1, 0]}
{"op": "point", "id": "E", "at": [4, 2, 0]}
{"op": "point", "id": "F", "at": [2, 5, 2]}
)");
  s.apply(kBisectorTool);
  s.apply(R"({"op": "define_tool", "name": "center_and_plane",
      "inputs": [{"id": "A", "kind": "point"}, {"id": "B", "kind": "point"}, {"id": "C", "kind": "point"}],
      "steps": [{"op": "bisector", "id": "b1", "P": "A", "Q": "B"},
                {"op": "bisector", "id": "b2", "P": "B", "Q": "C"},
                {"op": "plane", "id": "abc", "through": ["A", "B", "C"]},
                {"op": "intersect", "id": "l", "of": ["b1", "b2"]},
                {"op": "intersect", "id": "O", "of": ["l", "abc"]},
                {"op": "point", "id": "unused", "at": [9, 9, 9]}],
      "outputs": ["O", "abc"]})");
  const UserTool& t = *s.c.find_tool("center_and_plane");
  // The inner tool's steps are copied in; the step no output needs is dropped.
  std::vector<std::string> ids;
  for (const auto& step : t.steps) ids.push_back(step["id"]);
  EXPECT_EQ(ids, (std::vector<std::string>{"b1_m", "b1_pq", "b1", "b2_m", "b2_pq", "b2", "abc", "l", "O"}));
  for (const auto& step : t.steps) EXPECT_NE(s.c.registry().find(step["op"].get<std::string>()), nullptr);
  const auto out = s.apply(R"({"op": "center_and_plane", "id": "T", "A": "D", "B": "E", "C": "F", "color": "#ff0000"})");
  EXPECT_EQ(out.id, "T_O");
  expect_near(s.vec("T_O", "point"), circumcenter({1, 1, 0}, {4, 2, 0}, {2, 5, 2}), 1e-9);
  expect_near(s.vec("T_abc", "normal").cwiseAbs(), Vec3(2, -6, 11).normalized().cwiseAbs(), 1e-12);
  EXPECT_TRUE(s.c.find("T_abc")->definition.attributes.visible);
  EXPECT_FALSE(s.c.find("T_b1")->definition.attributes.visible);
  EXPECT_EQ(s.c.find("T_b1_m")->definition.attributes.color.value_or(""), "#ff0000");
  // The single-output tool applied directly: the output has the application's id.
  s.apply(R"({"op": "bisector", "id": "bis", "P": "D", "Q": "E"})");
  expect_near(s.vec("bis", "point"), Vec3(2.5, 1.5, 0), 1e-12);
  expect_near(s.vec("bis", "normal"), Vec3(3, 1, 0).normalized(), 1e-12);
}

TEST(UserTools, BadDefinitionsAreRejectedAndNothingChanges) {
  Scene s(kCircumcenterScene);
  s.apply(kBisectorTool);
  expect_rejected(s, R"({"op": "define_tool", "name": "midpoint", "inputs": ["A", "B"], "outputs": ["sab"]})",
                  "'midpoint' is a built-in operation");
  expect_rejected(s, R"({"op": "define_tool", "name": "move", "inputs": ["A", "B"], "outputs": ["sab"]})",
                  "built-in");
  expect_rejected(s, R"({"op": "define_tool", "name": "bisector", "inputs": ["A", "B"], "outputs": ["sab"]})",
                  "already defined");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": ["A", "B"], "outputs": ["O"]})",
                  "depends on 'C', which is not an input");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": ["A", "B", "C"], "outputs": ["sab"]})",
                  "the input 'C' is not used by any output");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": ["A", "sab"], "outputs": ["sab"]})",
                  "the output 'sab' is an input");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": ["A", "nothing"], "outputs": ["sab"]})",
                  "no object has the id 'nothing'");
  expect_rejected(s, R"({"op": "define_tool", "name": "loop", "inputs": [{"id": "P", "kind": "point"}],
      "steps": [{"op": "loop", "id": "x", "P": "P"}], "outputs": ["x"]})", "a tool cannot use itself");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "point"}],
      "steps": [{"op": "point", "id": "x", "at": [1, 2, 3]}, {"op": "midpoint", "id": "m", "of": ["P", "P"]}],
      "outputs": ["x", "m"]})", "the output 'x' does not depend on any input");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "point"}],
      "steps": [{"op": "midpoint", "id": "m", "of": ["P", "Z"]}], "outputs": ["m"]})",
                  "'Z' is neither an input of the tool nor an earlier step");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "plane"}],
      "steps": [{"op": "midpoint", "id": "m", "of": ["P", "P"]}], "outputs": ["m"]})",
                  "field 'of' takes a point");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "polygon"}],
      "steps": [{"op": "midpoint", "id": "m", "of": ["P", "P"]}], "outputs": ["m"]})", "not a kind");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "point"}],
      "steps": [{"op": "nonsense", "id": "m", "of": ["P", "P"]}], "outputs": ["m"]})",
                  "no operation or tool is called 'nonsense'");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "P", "kind": "point"}],
      "steps": [{"op": "bisector", "id": "b", "P": "P"}], "outputs": ["b"]})", "missing input 'Q' (the id of a point)");
  expect_rejected(s, R"({"op": "define_tool", "name": "t", "inputs": [{"id": "id", "kind": "point"}],
      "steps": [{"op": "midpoint", "id": "m", "of": ["id", "id"]}], "outputs": ["m"]})", "'id' cannot name an input");
}

TEST(UserTools, BadApplicationsAreRejectedAndNothingIsMade) {
  Scene s(kCircumcenterScene);
  expect_rejected(s, R"({"op": "circumcenter", "A": "D", "B": "E"})",
                  "tool 'circumcenter': missing field 'C' (op 'circumcenter') (its inputs: A (a point), B (a point), C (a point))");
  expect_rejected(s, R"({"op": "circumcenter", "A": "D", "B": "E", "C": "sab"})",
                  "field 'C': 'sab' is a plane, expected a point");
  expect_rejected(s, R"({"op": "circumcenter", "A": "D", "B": "E", "C": "nobody"})", "no object has the id 'nobody'");
  expect_rejected(s, R"({"op": "circumcenter", "A": "D", "B": "E", "C": "F", "through": ["D"]})", "unknown field 'through'");
  // A derived id that is taken: the steps made before it are taken back too.
  s.apply(R"({"op": "point", "id": "K_axis", "at": [0, 0, 5]})");
  expect_rejected(s, R"({"op": "circumcenter", "id": "K", "A": "D", "B": "E", "C": "F"})",
                  "step 'K_axis' (intersect): duplicate id 'K_axis'");
  EXPECT_FALSE(s.c.find("K_sab"));
  // After the rejection the construction goes on as before.
  s.apply(R"({"op": "circumcenter", "id": "M", "A": "D", "B": "E", "C": "F"})");
  expect_near(s.vec("M", "point"), circumcenter({1, 1, 0}, {4, 2, 0}, {2, 5, 2}), 1e-9);
}

TEST(UserTools, ToolsAreStateAndSurviveACheckpoint) {
  Scene s(kCircumcenterScene);
  Scene plain(R"({"op": "point", "id": "A", "at": [0, 0, 0]})");
  // A tool changes the state hash; the same commands give the same hash.
  Scene again(kCircumcenterScene);
  EXPECT_EQ(s.hash(), again.hash());
  Scene without(kConstruction + kMorePoints);
  EXPECT_NE(s.hash(), without.hash());
  s.apply(R"({"op": "circumcenter", "id": "K", "A": "D", "B": "E", "C": "F"})");
  const std::string bytes = ConstructionSnapshot::capture(s.c);
  Construction restored;
  ConstructionSnapshot::restore(restored, bytes).materialize_all();
  EXPECT_EQ(state_hash(restored), s.hash());
  ASSERT_NE(restored.find_tool("circumcenter"), nullptr);
  EXPECT_EQ(restored.find_tool("circumcenter")->to_command(), s.c.find_tool("circumcenter")->to_command());
  restored.apply(nlohmann::json::parse(R"({"op": "circumcenter", "id": "L", "A": "A", "B": "E", "C": "F"})"));
  s.apply(R"({"op": "circumcenter", "id": "L", "A": "A", "B": "E", "C": "F"})");
  EXPECT_EQ(state_hash(restored), s.hash());
  // A snapshot without tools has no "tools" member (old snapshots keep their bytes).
  EXPECT_EQ(ConstructionSnapshot::capture(plain.c).find("\"tools\""), std::string::npos);
}

TEST(UserTools, TheStepsFormOfACapturedToolDefinesTheSameTool) {
  Scene s(kCircumcenterScene);
  nlohmann::json steps_form = s.c.find_tool("circumcenter")->to_command();
  steps_form["name"] = "circumcenter_copy";
  s.c.apply(steps_form);
  s.apply(R"({"op": "circumcenter", "id": "K", "A": "D", "B": "E", "C": "F"})");
  s.apply(R"({"op": "circumcenter_copy", "id": "J", "A": "D", "B": "E", "C": "F"})");
  EXPECT_EQ(s.vec("K", "point"), s.vec("J", "point"));
}

}  // namespace
}  // namespace c3d
