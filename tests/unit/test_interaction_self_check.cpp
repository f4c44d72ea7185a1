// Check on the PIP: the layer asks (a "check_request" event) only where the
// session's exercise allows it and within its limit, and shows a front end's
// answer: tasks done on the status line, a hint per task not yet done.
#include <gtest/gtest.h>

#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

TEST(InteractionSelfCheck, TheFirstTwelveSystemButtonsStayWhereRecordedSessionsPressThem) {
  // Six rows of two over the system column, as before Animate, Run once and Check existed.
  using G = PanelGeometry;
  const PipLayout layout;
  std::vector<Widget> system;
  for (const Widget& w : layout.widgets(0, std::nullopt))
    if (w.type == WidgetType::SystemButton) system.push_back(w);
  ASSERT_EQ(system.size(), 17u);
  const double sw = (G::kSystem.x1 - G::kSystem.x0) / 2, sh = (G::kSystem.y1 - G::kSystem.y0) / 6;
  for (int i = 0; i < 12; ++i) {
    const Rect& r = system[i].rect;
    EXPECT_DOUBLE_EQ(r.x0, G::kSystem.x0 + (i % 2) * sw) << system[i].name;
    EXPECT_DOUBLE_EQ(r.y1, G::kSystem.y1 - (i / 2) * sh) << system[i].name;
    EXPECT_DOUBLE_EQ(r.y0, G::kSystem.y1 - (i / 2 + 1) * sh) << system[i].name;
  }
  const std::vector<std::string> late = {"sys:animate", "sys:animate_once", "sys:check"};
  for (int i = 12; i < 15; ++i) {
    EXPECT_EQ(system[i].name, late[i - 12]);
    EXPECT_GE(system[i].rect.x0, G::kStatus.x1 - 1e-12);  // beside the status line, not over it
    EXPECT_LE(system[i].rect.x1, G::kActions.x1 + 1e-12);
    EXPECT_EQ(system[i].rect.y0, G::kActions.y0);
    // Where they were before Slower and Faster came: 5 cm each from x = 0.02.
    EXPECT_NEAR(system[i].rect.x0, 0.02 + 0.05 * (i - 12), 1e-12);
    EXPECT_NEAR(system[i].rect.x1, 0.07 + 0.05 * (i - 12), 1e-12);
  }
  // Slower and Faster: 3 cm each, taken from the status line's right end.
  EXPECT_EQ(system[15].name, "sys:slower");
  EXPECT_EQ(system[16].name, "sys:faster");
  EXPECT_NEAR(system[15].rect.x0, -0.04, 1e-12);
  EXPECT_NEAR(system[15].rect.x1, -0.01, 1e-12);
  EXPECT_NEAR(system[16].rect.x0, -0.01, 1e-12);
  EXPECT_NEAR(system[16].rect.x1, 0.02, 1e-12);
  EXPECT_EQ(G::kStatus.x1, system[15].rect.x0);
}

TEST(InteractionSelfCheck, WithoutTheExercisesPermissionCheckIsAnError) {
  Construction c;
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:check");
  EXPECT_TRUE(events_of(rig.last, "check_request").empty());
  EXPECT_EQ(last_status(rig.last), "Check: this session's exercise offers no self-check");
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_EQ(layer.view(0).checks, 0);
}

TEST(InteractionSelfCheck, RequestsAreCountedLimitedAndAnswersShown) {
  Construction c;
  InteractionOptions o;
  o.self_check = true;
  o.max_checks = 2;
  InteractionLayer layer(c, o);
  Rig rig(layer);
  rig.start();
  rig.press("sys:check");
  auto requests = events_of(rig.last, "check_request");
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].data, (J{{"user", 0}, {"n", 1}, {"left", 1}}));
  EXPECT_EQ(last_status(rig.last), "Check 1: asking the grader");
  EXPECT_TRUE(rig.log.commands.empty());

  const J answer = {{"n", 1},
                    {"graded", true},
                    {"tasks",
                     {{{"name", "midpoint"}, {"done", true}, {"note", ""}},
                      {{"name", "tangent"}, {"done", false}, {"note", "this is the normal at P"}}}}};
  const LayerOutput shown = layer.answer_check(0, rig.t, answer);
  const auto checks = events_of(shown, "check");
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].data["done"], 1);
  EXPECT_EQ(checks[0].data["total"], 2);
  EXPECT_EQ(checks[0].data["left"], 1);
  EXPECT_EQ(checks[0].data["tasks"][1], (J{{"name", "tangent"}, {"done", false}, {"note", "this is the normal at P"}}));
  EXPECT_EQ(last_status(shown), "Check 1: 1 of 2 tasks done (1 checks left)");
  EXPECT_EQ(layer.view(0).help, "tangent: not yet - this is the normal at P");
  EXPECT_TRUE(shown.commands.empty());
  // The pen resting on Check keeps the hint; another widget shows its own help.
  rig.pen(*rig.widget_tip("sys:check"), false);
  EXPECT_EQ(layer.view(0).help, "tangent: not yet - this is the normal at P");
  rig.hover("sys:undo");
  EXPECT_NE(layer.view(0).help.find("Undo"), std::string::npos);

  const LayerOutput failed = layer.answer_check(0, rig.t, J{{"n", 1}, {"graded", false}, {"error", "too large"}});
  EXPECT_EQ(last_status(failed), "Check 1: not graded: too large (1 checks left)");

  rig.press("sys:check");
  ASSERT_EQ(events_of(rig.last, "check_request").size(), 1u);
  rig.press("sys:check");
  EXPECT_TRUE(events_of(rig.last, "check_request").empty());
  EXPECT_EQ(last_status(rig.last), "Check: no checks left (2 of 2 used)");
  EXPECT_EQ(layer.view(0).checks, 2);
}

}  // namespace
