// The pen in the scene: point mode (free and glued points), highlight,
// selection order, dragging free and glued points with one undo per drag.
#include <gtest/gtest.h>

#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

Vec3 point_of(const Construction& c, const std::string& id) {
  return std::get<PointValue>(*c.find(id)->evaluation.value).point;
}

TEST(InteractionPen, PointModeCreatesFreePointsAtTheTip) {
  Construction c;
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:point");
  EXPECT_TRUE(layer.view(0).point_mode);
  const std::size_t before = rig.log.commands.size();
  rig.click(Vec3(0.1, 0.2, 0.3));
  rig.click(Vec3(-0.1, 0.0, 0.25));
  ASSERT_EQ(rig.log.commands.size(), before + 2);
  const auto& cmd = rig.log.commands[before].command;
  EXPECT_EQ(cmd["op"], "point");
  EXPECT_EQ(cmd["at"], J::array({0.1, 0.2, 0.3}));
  EXPECT_EQ(cmd["user"], 0);
  EXPECT_EQ(rig.log.commands[before].user, 0);
  EXPECT_TRUE(rig.log.commands[before].hash);
  EXPECT_EQ(c.size(), 2u);
  EXPECT_EQ(last_status(rig.log), "created obj2 (point)");
}

TEST(InteractionPen, PointModeGluesToTheSelectedCurveOnly) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0]})");
  exec(c, R"({"op":"point","id":"C","at":[1,1,0]})");
  exec(c, R"({"op":"circle","id":"k","through":["A","B","C"]})");
  exec(c, R"({"op":"line","id":"l","through":["A","C"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("k");
  EXPECT_EQ(layer.view(0).selection, std::vector<std::string>{"k"});
  rig.press("sys:point");
  // Near the selected circle (centre (0.5, 0.5, 0), radius 0.7071): glued.
  const Vec3 near_circle(0.5 + 0.71, 0.5, 0.01);
  rig.move_to(near_circle);
  EXPECT_EQ(layer.view(0).highlight, "k");  // the glue target is highlighted
  rig.click(near_circle);
  const auto& glued = rig.log.commands.back().command;
  EXPECT_EQ(glued["op"], "point_on");
  EXPECT_EQ(glued["object"], "k");
  EXPECT_EQ(glued["near"], J::array({near_circle.x(), near_circle.y(), near_circle.z()}));
  const Vec3 p = point_of(c, c.objects().back().definition.id);
  EXPECT_NEAR((p - Vec3(0.5, 0.5, 0)).norm(), std::sqrt(0.5), 1e-12);
  // Near the unselected line: a free point.
  rig.click(Vec3(0.5, 0.51, 0));
  EXPECT_EQ(rig.log.commands.back().command["op"], "point");
  // The selection (the circle) is kept for the next steps.
  EXPECT_EQ(layer.view(0).selection, std::vector<std::string>{"k"});
}

TEST(InteractionPen, GlueToUnselectedIsAnOption) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"C","at":[1,1,0]})");
  exec(c, R"({"op":"line","id":"l","through":["A","C"]})");
  InteractionOptions o;
  o.glue_to_unselected = true;
  InteractionLayer layer(c, o);
  Rig rig(layer);
  rig.start();
  rig.press("sys:point");
  rig.click(Vec3(0.5, 0.51, 0));
  EXPECT_EQ(rig.log.commands.back().command["op"], "point_on");
  EXPECT_EQ(rig.log.commands.back().command["object"], "l");
}

TEST(InteractionPen, HighlightFollowsThePenAndClicksToggleTheSelectionInOrder) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0.5,0,0]})");
  exec(c, R"({"op":"point","id":"C","at":[0,0.5,0]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.move_to(Vec3(0.49, 0.01, 0));
  EXPECT_EQ(layer.view(0).highlight, "B");
  ASSERT_FALSE(events_of(rig.last, "highlight").empty());
  EXPECT_EQ(events_of(rig.last, "highlight").back().data["id"], "B");
  rig.move_to(Vec3(0.3, 0.3, 0.3));
  EXPECT_FALSE(layer.view(0).highlight);
  rig.select("C");
  rig.select("A");
  rig.select("B");
  EXPECT_EQ(layer.view(0).selection, (std::vector<std::string>{"C", "A", "B"}));
  rig.select("A");  // deselect keeps the others' order
  EXPECT_EQ(layer.view(0).selection, (std::vector<std::string>{"C", "B"}));
  rig.select("A");
  EXPECT_EQ(layer.view(0).selection, (std::vector<std::string>{"C", "B", "A"}));
  const auto sel = events_of(rig.log, "selection");
  ASSERT_FALSE(sel.empty());
  EXPECT_EQ(sel.back().data["ids"], J::array({"C", "B", "A"}));
  EXPECT_TRUE(rig.log.commands.empty());  // selecting is not a command
  // A click on empty space does nothing.
  rig.click(Vec3(2, 2, 2));
  EXPECT_EQ(layer.view(0).selection.size(), 3u);
}

TEST(InteractionPen, DragIsMovesWithOneTokenAndOneUndo) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0]})");
  exec(c, R"({"op":"midpoint","id":"M","of":["A","B"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  const std::string before = state_hash(c);
  const std::size_t position = c.undo_position();
  rig.drag("A", Vec3(0, 0.2, 0), 20);
  ASSERT_FALSE(rig.log.commands.empty());
  for (const auto& r : rig.log.commands) {
    EXPECT_EQ(r.command["op"], "move");
    EXPECT_EQ(r.command["id"], "A");
    EXPECT_EQ(r.command["drag"], "pen0:1");
  }
  EXPECT_NEAR((point_of(c, "A") - Vec3(0, 0.2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((point_of(c, "M") - Vec3(0.5, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(c.undo_position(), position + 1);
  EXPECT_EQ(layer.view(0).selection.size(), 0u);  // a drag does not select
  const auto drags = events_of(rig.log, "drag");
  ASSERT_EQ(drags.size(), 2u);
  EXPECT_EQ(drags[0].data["phase"], "start");
  EXPECT_EQ(drags[1].data["phase"], "end");
  // A second drag has the next token.
  rig.drag("A", Vec3(0.1, 0, 0), 5);
  EXPECT_EQ(rig.log.commands.back().command["drag"], "pen0:2");
  EXPECT_EQ(c.undo_position(), position + 2);
  rig.press("sys:undo");
  rig.press("sys:undo");
  EXPECT_EQ(state_hash(c), before);
  EXPECT_EQ(c.undo_position(), position);
}

TEST(InteractionPen, SmallJitterIsAClickNotADrag) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.move_to(Vec3(0.001, 0, 0));
  rig.pen(Vec3(0.001, 0, 0), true);
  rig.pen(Vec3(0.003, 0.001, 0), true);  // 2.2 mm: below the 4 mm threshold
  rig.pen(Vec3(0.002, 0, 0), false);
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_EQ(layer.view(0).selection, std::vector<std::string>{"A"});
}

TEST(InteractionPen, GluedPointsSlideAlongTheirObject) {
  Construction c;
  exec(c, R"({"op":"point","id":"O","at":[0,0,0]})");
  exec(c, R"({"op":"sphere","id":"s","center":"O","radius":0.5})");
  exec(c, R"({"op":"point_on","id":"P","object":"s","near":[1,0,0]})");
  exec(c, R"({"op":"line","id":"l","through":["O","P"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.drag("P", Vec3(0, 0.3, 0.1), 12);
  EXPECT_EQ(rig.log.commands.back().command["op"], "move");
  const Vec3 p = point_of(c, "P");
  EXPECT_NEAR(p.norm(), 0.5, 1e-9);
  EXPECT_GT(p.y(), 0.2);
}

TEST(InteractionPen, PressingOnOtherObjectsDoesNotMoveThem) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0]})");
  exec(c, R"({"op":"midpoint","id":"M","of":["A","B"]})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.drag("M", Vec3(0, 0.2, 0), 5);  // a midpoint is not free
  rig.drag("l", Vec3(0, 0.2, 0), 5);
  EXPECT_TRUE(rig.log.commands.empty());
}

TEST(InteractionPen, SamplesOutOfOrderAndUnknownDevices) {
  Construction c;
  InteractionLayer layer(c);
  journal::Sample s;
  s.t = 1.0;
  s.device = "camera0";
  EXPECT_TRUE(layer.feed(s).events.empty());
  s.device = "pen0";
  s.pos = Vec3(std::nan(""), 0, 0);
  EXPECT_TRUE(layer.feed(s).events.empty());  // skipped
  s.pos = Vec3(0, 0, 0);
  layer.feed(s);
  s.t = 0.5;
  EXPECT_THROW(layer.feed(s), c3d::Error);
  EXPECT_EQ(parse_device_name("pen12")->user, 12);
  EXPECT_FALSE(parse_device_name("pen01"));
  EXPECT_FALSE(parse_device_name("pen"));
  EXPECT_FALSE(parse_device_name("marker7"));
}

}  // namespace
