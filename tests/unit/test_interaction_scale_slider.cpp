// The scale slider (Transform menu, above parameter and angle): with a Dupin
// indicatrix or an osculating paraboloid selected it sets their scale, one
// `set` per new value, and the object is the one the language builds with
// that scale; new ones keep the language's default (the slider fills no new
// object), and the Transform menu's other widgets stay where they were.
#include <gtest/gtest.h>

#include "c3d/core/scene_writer.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

void sphere_scene(Construction& c) {
  exec(c, R"({"op":"point","id":"O","at":[0,0,0.5]})");
  exec(c, R"({"op":"sphere","id":"S","center":"O","radius":0.1})");
  exec(c, R"({"op":"point_on","id":"P","object":"S","near":[0,0,0.6]})");
  exec(c, R"({"op":"dupin_indicatrix","id":"D","surface":"S","point":"P"})");
  exec(c, R"({"op":"osculating_paraboloid","id":"Q","surface":"S","point":"P","scale":0.08})");
}

Construction& with_sphere(Construction& c) {
  sphere_scene(c);
  return c;
}

const Widget* find_widget(const std::vector<Widget>& ws, const std::string& name) {
  for (const Widget& w : ws)
    if (w.name == name) return &w;
  return nullptr;
}

const SliderSpec& scale_slider() {
  for (const SliderSpec& s : slider_specs())
    if (s.field == "scale") return s;
  throw std::runtime_error("no scale slider");
}

/// Presses the scale slider where its value is `step`.
void press_scale(Rig& rig, int64_t step) {
  const SliderSpec& s = scale_slider();
  const double f = (double(step - s.min_step) + 0.25) / double(s.max_step - s.min_step);
  const auto tip = rig.widget_tip("slider:scale", f);
  ASSERT_TRUE(tip);
  rig.move_to(*tip);
  rig.pen(*tip, true);
  rig.pen(*tip, false);
}

TEST(ScaleSlider, SitsAboveTheOtherSlidersWhichStayInTheBottomRows) {
  const PipLayout layout;
  const auto ws = layout.widgets(0, Menu::Transform);
  const Rect work = PanelGeometry::kWork;
  const double row = (work.y1 - work.y0) / PanelGeometry::kWorkRows;
  ASSERT_TRUE(find_widget(ws, "slider:angle") && find_widget(ws, "slider:parameter") && find_widget(ws, "slider:scale"));
  EXPECT_NEAR(find_widget(ws, "slider:angle")->rect.y0, work.y0, 1e-12);
  EXPECT_NEAR(find_widget(ws, "slider:parameter")->rect.y0, work.y0 + row, 1e-12);
  EXPECT_NEAR(find_widget(ws, "slider:scale")->rect.y0, work.y0 + 2 * row, 1e-12);
  // To the bit as before the scale slider came (recorded sessions press them there).
  const double old_bottom = work.y0 + 2 * row;
  EXPECT_EQ(find_widget(ws, "slider:parameter")->rect.y1, old_bottom);
  EXPECT_EQ(find_widget(ws, "slider:parameter")->rect.y0, old_bottom - row);
  EXPECT_EQ(find_widget(ws, "slider:angle")->rect.y1, old_bottom - 1 * row);
  EXPECT_EQ(find_widget(ws, "slider:angle")->rect.y0, old_bottom - 1 * row - row);
  // The eight buttons keep their rows (full height, from the top).
  std::size_t buttons = 0;
  for (const Widget& w : ws)
    if (w.type == WidgetType::OpButton) {
      ++buttons;
      EXPECT_NEAR(w.rect.y1 - w.rect.y0, row, 1e-12) << w.name;
      EXPECT_GE(w.rect.y0, work.y1 - 2 * row - 1e-12) << w.name;
    }
  EXPECT_EQ(buttons, 8u);
  // Diffgeo (with the scaled operations) shows no slider; its buttons keep the whole work area.
  for (const Widget& w : layout.widgets(0, Menu::Diffgeo)) EXPECT_NE(w.type, WidgetType::Slider) << w.name;
  EXPECT_FALSE(layout.shows_sliders(Menu::Diffgeo));
  EXPECT_NE(help_note(*find_widget(ws, "slider:scale")).find("Dupin indicatrix"), std::string::npos);
  EXPECT_EQ(scale_slider().value(scale_slider().initial_step), 1.0);
}

TEST(ScaleSlider, SetsTheScaleOfTheSelectedIndicatrixAsTheLanguageBuildsIt) {
  Construction c;
  InteractionLayer layer(with_sphere(c));
  Rig rig(layer);
  rig.start();
  rig.select("D");
  ASSERT_EQ(layer.view(0).selection, std::vector<std::string>{"D"});
  rig.open(Menu::Transform);
  const std::size_t before = rig.log.commands.size();
  press_scale(rig, 50);
  ASSERT_EQ(rig.log.commands.size(), before + 1) << dump(rig.log);
  EXPECT_EQ(rig.log.commands.back().command.dump(), R"({"op":"set","id":"D","scale":0.5})");
  EXPECT_EQ(layer.view(0).slider_values.at("scale"), 0.5);
  // The same object as the language's indicatrix of scale 0.5.
  Construction typed;
  sphere_scene(typed);
  exec(typed, R"({"op":"set","id":"D","scale":0.5})");
  Construction made;
  exec(made, R"({"op":"point","id":"O","at":[0,0,0.5]})");
  exec(made, R"({"op":"sphere","id":"S","center":"O","radius":0.1})");
  exec(made, R"({"op":"point_on","id":"P","object":"S","near":[0,0,0.6]})");
  exec(made, R"({"op":"dupin_indicatrix","id":"D","surface":"S","point":"P","scale":0.5})");
  EXPECT_EQ(object_to_json(c, *c.find("D")).dump(), object_to_json(made, *made.find("D")).dump());
  EXPECT_EQ(object_to_json(typed, *typed.find("D")).dump(), object_to_json(made, *made.find("D")).dump());
  // Undo takes the scale back to the default.
  rig.press("sys:undo");
  Construction fresh;
  sphere_scene(fresh);
  EXPECT_EQ(object_to_json(c, *c.find("D")).dump(), object_to_json(fresh, *fresh.find("D")).dump());
}

TEST(ScaleSlider, SelectingAParaboloidMovesTheSliderToItsScaleAndNewIndicatricesKeepTheDefault) {
  Construction c;
  InteractionLayer layer(with_sphere(c));
  Rig rig(layer);
  rig.start();
  rig.select("Q");
  ASSERT_EQ(layer.view(0).selection, std::vector<std::string>{"Q"});
  EXPECT_EQ(layer.view(0).slider_values.at("scale"), 0.08);  // the paraboloid's
  rig.open(Menu::Transform);
  const std::size_t before = rig.log.commands.size();
  press_scale(rig, 20);
  ASSERT_EQ(rig.log.commands.size(), before + 1) << dump(rig.log);
  EXPECT_EQ(rig.log.commands.back().command.dump(), R"({"op":"set","id":"Q","scale":0.2})");
  rig.press("sys:deselect");
  // A new indicatrix from the PIP: no scale field, though the slider is at 0.2.
  rig.select("S");
  rig.select("P");
  rig.press("op:dupin_indicatrix");
  ASSERT_FALSE(rig.last.commands.empty()) << last_status(rig.last);
  EXPECT_EQ(rig.last.commands.back().command.value("op", ""), "dupin_indicatrix");
  EXPECT_FALSE(rig.last.commands.back().command.contains("scale")) << rig.last.commands.back().command.dump();
}

}  // namespace
