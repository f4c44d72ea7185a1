// User tools at the PIP: the Tools menu's define buttons save the selection
// as a tool (a define_tool command), the tool's button appears in the menu
// and applies it to the next selection, and the commands replay to the same
// state.
#include <gtest/gtest.h>

#include "c3d/core/interaction/interaction_layer.h"
#include "interaction_test_support.h"

namespace c3d::interaction {
namespace {

using itest::Rig;

void build_midpoint_scene(Construction& c) {
  itest::add_point(c, "A", Vec3(0, 0, 0));
  itest::add_point(c, "B", Vec3(0.2, 0, 0));
  itest::exec(c, R"({"op": "midpoint", "id": "M", "of": ["A", "B"]})");
  itest::add_point(c, "C", Vec3(0, 0.3, 0.1));
  itest::add_point(c, "D", Vec3(0.3, 0.3, 0.1));
}

TEST(UserToolsPip, DefineButtonsSaveTheSelectionAsAToolAndItsButtonAppliesIt) {
  Construction c;
  build_midpoint_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  // Pressing save before choosing inputs says what to do.
  rig.open(Menu::Tools);
  rig.press("tool:save");
  EXPECT_NE(itest::last_status(rig.last).find("choose the tool's inputs first"), std::string::npos);
  rig.select("A");
  rig.select("B");
  rig.press("tool:inputs");
  EXPECT_NE(itest::last_status(rig.last).find("Inputs of the new tool: A, B"), std::string::npos);
  EXPECT_TRUE(layer.view(0).selection.empty());
  rig.select("M");
  rig.press("tool:save");
  ASSERT_NE(c.find_tool("tool1"), nullptr) << itest::last_status(rig.last);
  ASSERT_EQ(rig.last.commands.size(), 1u);
  EXPECT_EQ(rig.last.commands[0].command["op"], "define_tool");
  EXPECT_EQ(rig.last.commands[0].command["inputs"], nlohmann::ordered_json::array({"A", "B"}));
  EXPECT_EQ(rig.last.commands[0].command["outputs"], nlohmann::ordered_json::array({"M"}));
  // Its button is in the Tools menu now; pressing it with C, D selected applies it.
  ASSERT_EQ(layer.layout().buttons(Menu::Tools).size(), 1u);
  EXPECT_EQ(layer.layout().buttons(Menu::Tools)[0].name, "op:tool1");
  rig.select("C");
  rig.select("D");
  rig.press("op:tool1");
  ASSERT_EQ(rig.last.commands.size(), 1u) << itest::last_status(rig.last);
  const auto& cmd = rig.last.commands[0].command;
  EXPECT_EQ(cmd["op"], "tool1");
  EXPECT_EQ(cmd["A"], "C");
  EXPECT_EQ(cmd["B"], "D");
  const auto id = rig.last.outcomes[0].id;
  const auto p = std::get<PointValue>(*c.find(id)->evaluation.value).point;
  EXPECT_LT((p - Vec3(0.15, 0.3, 0.1)).norm(), 1e-15);
  // Replaying the layer's commands on the same start gives the same state.
  Construction replayed;
  build_midpoint_scene(replayed);
  for (const auto& r : rig.log.commands) replayed.apply(nlohmann::json(r.command));
  EXPECT_EQ(state_hash(replayed), state_hash(c));
}

TEST(UserToolsPip, AToolDefinedByACommandAppearsInTheMenuWithItsHelp) {
  Construction c;
  build_midpoint_scene(c);
  itest::exec(c, R"({"op": "define_tool", "name": "middle", "help": "The middle of two points.",
                    "inputs": ["A", "B"], "outputs": ["M"]})");
  InteractionLayer layer(c);
  ASSERT_EQ(layer.layout().buttons(Menu::Tools).size(), 1u);
  Rig rig(layer);
  rig.start();
  rig.open(Menu::Tools);
  rig.hover("op:middle");
  const auto hover = itest::events_of(rig.last, "hover");
  ASSERT_FALSE(hover.empty());
  const std::string help = hover.back().data["help"];
  EXPECT_EQ(help.rfind("middle: The middle of two points. Select: ", 0), 0u) << help;
}

}  // namespace
}  // namespace c3d::interaction
