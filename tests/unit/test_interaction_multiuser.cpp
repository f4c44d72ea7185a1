// Several users: each with pen, PIP and HMD; objects carry their creator's
// user and colour; anyone may modify anyone's objects; selections, modes and
// menus are per user; gaze events are throttled per user in session time.
#include <gtest/gtest.h>

#include <set>

#include "c3d/core/interaction/user_colors.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

TEST(InteractionMultiUser, ObjectsCarryTheirCreatorsUserAndColour) {
  Construction c;
  InteractionLayer layer(c);
  Rig u0(layer, 0, Vec3(0, 0, -2)), u1(layer, 1, Vec3(2, 0, -2));
  u0.start();
  u1.t = u0.t;
  u1.start();
  u0.t = u1.t;
  u0.press("sys:point");
  u1.t = u0.t;
  u1.press("sys:point");
  u0.t = u1.t;
  EXPECT_TRUE(layer.view(0).point_mode);
  EXPECT_TRUE(layer.view(1).point_mode);
  u0.click(Vec3(0, 0, 0));
  u1.t = u0.t;
  u1.click(Vec3(0.5, 0, 0));
  const auto objects = c.objects();
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].definition.attributes.user, 0);
  EXPECT_EQ(objects[1].definition.attributes.user, 1);
  EXPECT_EQ(display_color(objects[0].definition.attributes), user_color(0));
  EXPECT_EQ(display_color(objects[1].definition.attributes), user_color(1));
  EXPECT_NE(user_color(0), user_color(1));
  EXPECT_EQ(layer.view(1).color, user_color(1));
  EXPECT_EQ(u1.log.commands.back().user, 1);
  EXPECT_EQ(u1.log.commands.back().command["user"], 1);
  std::set<std::string> colours;
  for (int i = 0; i < kUserColorCount; ++i) colours.insert(user_color(i));
  EXPECT_EQ(colours.size(), std::size_t(kUserColorCount));
  EXPECT_EQ(user_color(kUserColorCount), user_color(0));
  Attributes own;
  own.user = 1;
  own.color = "#123456";
  EXPECT_EQ(display_color(own), "#123456");
  EXPECT_EQ(layer.users(), (std::vector<int64_t>{0, 1}));
}

TEST(InteractionMultiUser, AnyoneMayModifyAnyonesObjects) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0],"user":0})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0],"user":0})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"],"user":0})");
  InteractionLayer layer(c);
  Rig u0(layer, 0, Vec3(0, 0, -2)), u1(layer, 1, Vec3(2, 0, -2));
  u0.start();
  u1.t = u0.t;
  u1.start();
  // User 1 drags user 0's point: the drag token is user 1's pen.
  u1.drag("A", Vec3(0, 0.3, 0), 6);
  ASSERT_FALSE(u1.log.commands.empty());
  EXPECT_EQ(u1.log.commands.back().command["drag"], "pen1:1");
  EXPECT_EQ(u1.log.commands.back().user, 1);
  EXPECT_EQ(c.find("A")->definition.attributes.user, 0);  // still user 0's point
  // Selections are per user; deleting prunes the other user's selection.
  u0.t = u1.t;
  u0.select("l");
  u1.t = u0.t;
  u1.select("B");
  EXPECT_EQ(layer.view(0).selection, std::vector<std::string>{"l"});
  EXPECT_EQ(layer.view(1).selection, std::vector<std::string>{"B"});
  u1.press("sys:delete");  // B and l go
  EXPECT_TRUE(layer.view(0).selection.empty());
  const auto sel = events_of(u1.last, "selection");
  bool user0_told = false;
  for (const auto& e : sel) user0_told |= e.data["user"] == 0 && e.data["ids"].empty();
  EXPECT_TRUE(user0_told);
  // Menus and modes are per user.
  u0.t = u1.t;
  u0.press("menu_right");
  EXPECT_EQ(layer.view(0).menu_offset, 1);
  EXPECT_EQ(layer.view(1).menu_offset, 0);
}

TEST(InteractionMultiUser, EachPenUsesItsOwnPip) {
  Construction c;
  InteractionLayer layer(c);
  Rig u0(layer, 0, Vec3(0, 0, -2)), u1(layer, 1, Vec3(2, 0, -2));
  u0.start();
  u1.t = u0.t;
  u1.start();
  // User 0's pen on user 1's panel is in the scene for user 0: nothing happens there.
  const Vec3 on_pip1 = *u1.widget_tip("sys:point");
  u0.t = u1.t;
  u0.click(on_pip1);
  EXPECT_FALSE(layer.view(0).point_mode);
  EXPECT_FALSE(layer.view(1).point_mode);
  EXPECT_FALSE(layer.view(0).pen_at_pip);
}

TEST(InteractionMultiUser, GazeIsTheViewpointThrottledInSessionTime) {
  Construction c;
  InteractionLayer layer(c);
  LayerOutput out;
  for (int i = 0; i < 120; ++i)
    for (int64_t user : {0, 1}) {
      journal::Sample s;
      s.t = i / 120.0;
      s.device = device_name(DeviceType::Hmd, user);
      s.pos = Vec3(user, -1, 1.6);
      s.rot = {std::cos(M_PI / 4), std::sin(M_PI / 4), 0, 0};  // looking along +y
      out.append(layer.feed(s));
    }
  const auto gaze = events_of(out, "gaze");
  ASSERT_EQ(gaze.size(), 20u);  // 10 per user in one second (every 0.1 s)
  EXPECT_EQ(gaze[0].data["user"], 0);
  EXPECT_EQ(gaze[1].data["user"], 1);
  const Vec3 dir(gaze[0].data["direction"][0], gaze[0].data["direction"][1],
                 gaze[0].data["direction"][2]);
  EXPECT_NEAR((dir - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  const Vec3 up(gaze[0].data["up"][0], gaze[0].data["up"][1], gaze[0].data["up"][2]);
  EXPECT_NEAR((up - Vec3(0, 0, 1)).norm(), 0, 1e-12);
  ASSERT_TRUE(layer.view(1).viewpoint);
  EXPECT_EQ(layer.view(1).viewpoint->position, Vec3(1, -1, 1.6));
  EXPECT_TRUE(out.commands.empty());
}

}  // namespace
