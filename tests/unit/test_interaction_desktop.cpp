// Desktop mode (seed 5.5.2, table 2): keys move a virtual pen and PIP and the
// viewpoint, producing ordinary samples; replaying those samples without the
// keys gives the same commands.
#include <gtest/gtest.h>

#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

Vec3 pos(const journal::Sample& s) { return s.pos; }

TEST(InteractionDesktop, KeyMapMovesAndTurnsTheDevices) {
  DesktopRig rig;
  const Vec3 home = rig.pen().position;
  auto key = [&](const char* k, bool down = true) { return rig.on_key({1.0, 0, k, down}); };
  auto s = key("right");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].device, "pen0");
  EXPECT_NEAR((pos(s[0]) - (home + Vec3(DesktopRig::kStep, 0, 0))).norm(), 0, 1e-15);
  key("left");
  key("up");
  EXPECT_NEAR((rig.pen().position - (home + Vec3(0, DesktopRig::kStep, 0))).norm(), 0, 1e-15);
  key("down");
  key("page_up");
  EXPECT_NEAR((rig.pen().position - (home + Vec3(0, 0, DesktopRig::kStep))).norm(), 0, 1e-15);
  key("page_down");
  // Rotations about the world axes, counter-clockwise and back.
  const Eigen::Quaterniond q0 = rig.pen().rotation;
  for (const char* k : {"w", "d", "t"}) {
    key(k);
    EXPECT_GT(q0.angularDistance(rig.pen().rotation), 0.2);
  }
  for (const char* k : {"r", "g", "e"}) key(k);
  EXPECT_LT(q0.angularDistance(rig.pen().rotation), 1e-12);
  // t turns counter-clockwise about z: the pen's axis (+y at home) turns towards -x.
  key("t");
  EXPECT_LT(rig.pen().axis(0).x(), -0.2);
  // 1: the pen returns home.
  key("right");
  auto h = key("1");
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(rig.pen().position, DesktopRig::home_pen().position);
  // 0: the keys move the PIP; again: the pen.
  EXPECT_TRUE(key("0").empty());
  EXPECT_TRUE(rig.moving_pip());
  auto p = key("left");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].device, "pip0");
  key("0");
  EXPECT_EQ(key("left")[0].device, "pen0");
  // home / end: the viewpoint.
  auto e = key("end");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].device, "hmd0");
  EXPECT_NEAR(e[0].pos.y(), DesktopRig::home_hmd().position.y() - DesktopRig::kBack, 1e-12);
  key("home");
  EXPECT_EQ(rig.hmd().position, DesktopRig::home_hmd().position);
  // space: the pen button, down and up.
  EXPECT_EQ(key("space")[0].buttons, 1);
  EXPECT_TRUE(key("space").empty());  // auto-repeat: no change
  EXPECT_EQ(key("space", false)[0].buttons, 0);
  // Unknown keys and key-ups do nothing.
  EXPECT_TRUE(key("f").empty());
  EXPECT_TRUE(key("q").empty());
  EXPECT_TRUE(key("left", false).empty());
}

TEST(InteractionDesktop, HomeViewLooksAtThePipAndThePenPointsAway) {
  const Pose hmd = DesktopRig::home_hmd(), pip = DesktopRig::home_pip(), pen = DesktopRig::home_pen();
  const Vec3 view = -hmd.axis(2);
  EXPECT_NEAR((view - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((hmd.axis(1) - Vec3(0, 0, 1)).norm(), 0, 1e-12);
  EXPECT_GT((pip.position - hmd.position).dot(view), 0);       // the PIP is in front
  EXPECT_LT(pip.axis(2).dot(view), -0.99);                     // facing the viewer
  EXPECT_NEAR((pen.axis(0) - Vec3(0, 1, 0)).norm(), 0, 1e-12);  // pointing away from the user
}

/// Keys that move the pen from home onto the PIP's Point button, press it,
/// come back and click: a point in point mode.
std::vector<KeyEvent> point_by_keys() {
  std::vector<KeyEvent> keys;
  double t = 0;
  auto add = [&](const char* k, int n = 1, bool down = true) {
    for (int i = 0; i < n; ++i) keys.push_back({t += 0.05, 0, k, down});
  };
  add("left", 12);  // x 0 -> -0.12: panel x 0.13 (the system column)
  add("down", 5);   // y -0.40 -> -0.45: on the panel's plane
  add("page_up", 2);  // z 0.30 -> 0.32: panel y 0.07 (the top row: Point)
  add("space");
  add("space", 1, false);
  add("1");  // home
  add("right", 20);
  add("space");
  add("space", 1, false);
  return keys;
}

TEST(InteractionDesktop, KeysAloneBuildAPoint) {
  Construction c;
  InteractionLayer layer(c);
  LayerOutput out;
  for (const KeyEvent& k : point_by_keys()) out.append(layer.feed_key(k));
  EXPECT_TRUE(layer.view(0).point_mode) << layer.view(0).status;
  ASSERT_EQ(out.commands.size(), 1u) << layer.view(0).status;
  EXPECT_EQ(out.commands[0].command["op"], "point");
  const Vec3 at(out.commands[0].command["at"][0], out.commands[0].command["at"][1],
                out.commands[0].command["at"][2]);
  EXPECT_NEAR((at - (DesktopRig::home_pen().position + Vec3(0.2, 0, 0))).norm(), 0, 1e-12);
  // The first key's output starts with the home samples of the three devices.
  ASSERT_GE(out.samples.size(), 4u);
  EXPECT_EQ(out.samples[0].device, "hmd0");
  EXPECT_EQ(out.samples[1].device, "pip0");
  EXPECT_EQ(out.samples[2].device, "pen0");
  // Replaying the samples (no keys) through a new layer gives the same commands.
  Construction c2;
  InteractionLayer replay(c2);
  LayerOutput again;
  for (const auto& s : out.samples) again.append(replay.feed(s));
  EXPECT_EQ(dump(again), dump(out));
  EXPECT_EQ(state_hash(c2), state_hash(c));
}

TEST(InteractionDesktop, KeysContinueFromWhereTheMouseOrAHeadsetLeftThePen) {
  Construction c;
  InteractionLayer layer(c);
  journal::Sample pen;
  pen.t = 1.0;
  pen.device = "pen0";
  pen.pos = Vec3(0.3, 0.2, 0.1);
  layer.feed(pen);
  // The first key: home samples only for the devices not seen (hmd, pip),
  // then the pen moved one step from where it was.
  const LayerOutput first = layer.feed_key(KeyEvent{1.1, 0, "right", true});
  ASSERT_EQ(first.samples.size(), 3u);
  EXPECT_EQ(first.samples[0].device, "hmd0");
  EXPECT_EQ(first.samples[1].device, "pip0");
  EXPECT_EQ(first.samples[2].device, "pen0");
  EXPECT_NEAR((first.samples[2].pos - Vec3(0.3 + DesktopRig::kStep, 0.2, 0.1)).norm(), 0, 1e-15);
  // The pen moved by another device again: the next key starts there.
  pen.t = 1.2;
  pen.pos = Vec3(-0.1, 0.0, 0.25);
  layer.feed(pen);
  const LayerOutput second = layer.feed_key(KeyEvent{1.3, 0, "page_up", true});
  ASSERT_EQ(second.samples.size(), 1u);
  EXPECT_NEAR((second.samples[0].pos - Vec3(-0.1, 0.0, 0.25 + DesktopRig::kStep)).norm(), 0, 1e-15);
}

}  // namespace
