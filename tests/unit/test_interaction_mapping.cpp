// From a selection to a command (input_mapping.h), without devices: kinds and
// order, alternatives, backtracking, lists, grids, slider values and messages.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "c3d/core/interaction/input_mapping.h"
#include "c3d/core/operation_registry.h"

namespace {

using namespace c3d;
using namespace c3d::interaction;
using J = nlohmann::ordered_json;

const OperationSpec& op(const char* name) { return *OperationRegistry::builtin().find(name); }

MappingResult map(const char* name, std::vector<SelectedObject> sel,
                  std::map<std::string, double, std::less<>> values = {},
                  std::vector<std::size_t> rows = {}) {
  MappingInput in;
  in.selection = std::move(sel);
  in.values = std::move(values);
  in.row_ends = std::move(rows);
  return map_selection(op(name), in);
}

TEST(InteractionMapping, ListsOfVariableLengthTakeTheRest) {
  const auto r = map("general_sweep", {{"cv", Kind::Curve}, {"k1", Kind::Circle}, {"k2", Kind::Circle}});
  ASSERT_TRUE(r.command) << r.error;
  EXPECT_EQ(*r.command, J::parse(R"({"op":"general_sweep","path":"cv","profiles":["k1","k2"]})"));
  const auto b = map("bspline", {{"a", Kind::Point}, {"b", Kind::Point}, {"c", Kind::Point}});
  EXPECT_EQ((*b.command)["control"], J::parse(R"(["a","b","c"])"));
  EXPECT_FALSE(b.command->contains("degree"));  // optional, no slider: the default
}

TEST(InteractionMapping, BacktrackingFindsTheAssignment) {
  const auto r = map("revolve", {{"ax", Kind::Line}, {"cv", Kind::Curve}});
  ASSERT_TRUE(r.command) << r.error;
  EXPECT_EQ((*r.command)["profile"], "cv");
  EXPECT_EQ((*r.command)["axis"], "ax");
  const auto two_lines = map("revolve", {{"l1", Kind::Line}, {"l2", Kind::Line}});
  EXPECT_EQ((*two_lines.command)["profile"], "l1");  // same kind: selection order
  EXPECT_EQ((*two_lines.command)["axis"], "l2");
  const auto sweep = map("helical_sweep", {{"s", Kind::Sphere}, {"ax", Kind::Line}}, {{"parameter", 0.02}});
  EXPECT_EQ((*sweep.command)["axis"], "ax");
  EXPECT_EQ((*sweep.command)["profile"], "s");
}

TEST(InteractionMapping, SlidersFillNumericFields) {
  const auto none = map("helix", {{"ax", Kind::Line}, {"p", Kind::Point}});
  EXPECT_FALSE(none.command);  // parameter or height needed, no slider value given
  const auto h = map("helix", {{"ax", Kind::Line}, {"p", Kind::Point}}, {{"parameter", 0.02}, {"angle", 720}});
  ASSERT_TRUE(h.command) << h.error;
  EXPECT_EQ(*h.command,
            J::parse(R"({"op":"helix","axis":"ax","point":"p","parameter":0.02,"angle":720.0})"));
}

TEST(InteractionMapping, MessagesNameWhatIsNeededAndWhatIsSelected) {
  const auto r = map("sphere", {{"c", Kind::Point}});
  ASSERT_FALSE(r.command);
  EXPECT_EQ(r.error, "sphere needs center (a point), point (a point); selected: 1 point");
  const auto e = map("tangent", {});
  EXPECT_EQ(e.error, "tangent needs curve (a line, circle, ellipse or curve), point (a point on the "
                     "curve); nothing is selected");
  EXPECT_EQ(describe_selection({{"a", Kind::Point}, {"k", Kind::Curve}, {"b", Kind::Point},
                                {"f", Kind::Curvatures}}),
            "2 points, 1 curve and 1 curvatures");
}

TEST(InteractionMapping, GridsFollowTheRowEnds) {
  std::vector<SelectedObject> six;
  for (const char* id : {"a", "b", "c", "d", "e", "f"}) six.push_back({id, Kind::Point});
  const auto r = map("nurbs_surface", six, {}, {2, 4});
  ASSERT_TRUE(r.command) << r.error;
  EXPECT_EQ((*r.command)["control"], J::parse(R"([["a","b"],["c","d"],["e","f"]])"));
  const auto bad = map("nurbs_surface", six, {}, {2, 5});
  EXPECT_FALSE(bad.command);
  EXPECT_NE(bad.error.find("Row button"), std::string::npos);
  const auto square = map("nurbs_surface", {six[0], six[1], six[2], six[3]});
  EXPECT_EQ((*square.command)["control"], J::parse(R"([["a","b"],["c","d"]])"));
}

TEST(InteractionMapping, ChoicesAndNamedFields) {
  MappingInput in;
  in.selection = {{"k", Kind::Curve}};
  in.choice = "yz";
  const auto r = map_selection(op("project"), in);
  EXPECT_EQ(*r.command, J::parse(R"({"op":"project","object":"k","onto":"yz"})"));
  in.choice.reset();
  EXPECT_FALSE(map_selection(op("project"), in).command);  // a plane is needed then
  in.selection.push_back({"pl", Kind::Plane});
  EXPECT_EQ((*map_selection(op("project"), in).command)["onto"], "pl");
}

TEST(InteractionMapping, OperationsWithoutPipInputsSaySo) {
  EXPECT_EQ(describe_inputs(op("point")), "(cannot be built from the PIP)");
  EXPECT_FALSE(map("point", {}).command);
}

}  // namespace
