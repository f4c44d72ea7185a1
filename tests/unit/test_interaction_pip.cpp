// The PIP: menu bar scrolling, one button per registry operation, help notes,
// hover previews that are never commands, pressing with right and wrong
// inputs, every system button and the sliders.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>

#include "c3d/core/interaction/input_mapping.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

std::vector<std::string> names(const std::vector<Menu>& menus) {
  std::vector<std::string> out;
  for (Menu m : menus) out.emplace_back(menu_name(m));
  return out;
}

/// A construction with a few points, a curve and a point on it.
void curve_scene(Construction& c) {
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0.3,0.2,0]})");
  exec(c, R"({"op":"point","id":"C","at":[0.6,0,0.2]})");
  exec(c, R"({"op":"point","id":"D","at":[0.9,0.3,0.1]})");
  exec(c, R"({"op":"interpolate","id":"k","through":["A","B","C","D"]})");
  exec(c, R"({"op":"point_on","id":"P","object":"k","near":[0.45,0.1,0.1]})");
}

TEST(InteractionPip, MenuBarScrollsCyclically) {
  Construction c;
  InteractionLayer layer(c);
  const PipLayout& layout = layer.layout();
  EXPECT_EQ(names(layout.bar()), (std::vector<std::string>{"2D", "3D", "Construct", "Intersect",
                                                           "Transform", "Diffgeo", "Measure", "Tools"}));
  Rig rig(layer);
  rig.start();
  EXPECT_EQ(names(layer.view(0).visible_menus),
            (std::vector<std::string>{"2D", "3D", "Construct", "Intersect"}));
  rig.press("menu_right");  // items shift left: a new one appears on the right
  EXPECT_EQ(names(layer.view(0).visible_menus),
            (std::vector<std::string>{"3D", "Construct", "Intersect", "Transform"}));
  const auto menu = events_of(rig.last, "menu");
  ASSERT_EQ(menu.size(), 1u);
  EXPECT_EQ(menu[0].data["visible"], J::array({"3D", "Construct", "Intersect", "Transform"}));
  rig.press("menu_left");
  rig.press("menu_left");  // items shift right: Tools comes in from the left
  EXPECT_EQ(names(layer.view(0).visible_menus),
            (std::vector<std::string>{"Tools", "2D", "3D", "Construct"}));
  for (std::size_t i = 0; i < layout.bar().size(); ++i) rig.press("menu_right");
  EXPECT_EQ(names(layer.view(0).visible_menus),
            (std::vector<std::string>{"Tools", "2D", "3D", "Construct"}));  // a full cycle
  EXPECT_TRUE(rig.log.commands.empty());
}

TEST(InteractionPip, TabsOpenAndCloseTheirMenus) {
  Construction c;
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  EXPECT_FALSE(rig.widget_tip("op:line"));
  rig.press("tab:2D");
  EXPECT_EQ(layer.view(0).open_menu, Menu::TwoD);
  EXPECT_TRUE(rig.widget_tip("op:line"));
  EXPECT_TRUE(rig.widget_tip("op:circle"));
  rig.press("tab:3D");
  EXPECT_FALSE(rig.widget_tip("op:line"));
  EXPECT_TRUE(rig.widget_tip("op:sphere"));
  rig.press("tab:3D");
  EXPECT_FALSE(layer.view(0).open_menu);
}

TEST(InteractionPip, EveryOperationHasAButtonInOneMenu) {
  const PipLayout layout;
  std::set<std::string> on_bar;
  for (Menu m : layout.bar())
    for (const OpButton& b : layout.buttons(m))
      if (!b.choice && !b.alternative) {
        EXPECT_TRUE(on_bar.insert(b.op->name).second) << b.op->name;
      }
  for (const auto& op : OperationRegistry::builtin().all()) {
    if (op->menu == Menu::Points) {
      EXPECT_FALSE(on_bar.count(op->name));  // made in point mode
      continue;
    }
    EXPECT_TRUE(on_bar.count(op->name)) << op->name << " has no button";
    EXPECT_EQ(std::count_if(layout.buttons(op->menu).begin(), layout.buttons(op->menu).end(),
                            [&](const OpButton& b) {
                              return b.op == op.get() && !b.choice && !b.alternative;
                            }),
              1);
  }
  // Every menu's buttons fit the work area without overlapping anything.
  for (Menu m : layout.bar()) {
    const auto widgets = layout.widgets(0, m);
    for (std::size_t i = 0; i < widgets.size(); ++i) {
      const Rect& a = widgets[i].rect;
      EXPECT_GE(a.x0, -PanelGeometry::kHalfWidth - 1e-12);
      EXPECT_LE(a.x1, PanelGeometry::kHalfWidth + 1e-12);
      // Only the system buttons after the column's twelve sit lower, beside the status line.
      const bool beside_status = widgets[i].type == WidgetType::SystemButton && a.y1 <= PanelGeometry::kWork.y0 + 1e-12;
      EXPECT_GE(a.y0, (beside_status ? PanelGeometry::kActions.y0 : PanelGeometry::kWork.y0) - 1e-12) << widgets[i].name;
      if (beside_status) {
        EXPECT_GE(a.x0, PanelGeometry::kStatus.x1 - 1e-12) << widgets[i].name;
      }
      for (std::size_t j = i + 1; j < widgets.size(); ++j) {
        const Rect& b = widgets[j].rect;
        const bool overlap = a.x0 < b.x1 - 1e-12 && b.x0 < a.x1 - 1e-12 && a.y0 < b.y1 - 1e-12 &&
                             b.y0 < a.y1 - 1e-12;
        EXPECT_FALSE(overlap) << widgets[i].name << " / " << widgets[j].name;
      }
    }
  }
  EXPECT_TRUE(layout.shows_sliders(Menu::Transform));
  EXPECT_FALSE(layout.shows_sliders(Menu::Diffgeo));
}

TEST(InteractionPip, HoverShowsHelpNamingTheInputs) {
  Construction c;
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.open(Menu::Diffgeo);
  rig.hover("op:curvature_circle");
  const auto hover = events_of(rig.last, "hover");
  ASSERT_EQ(hover.size(), 1u);
  EXPECT_EQ(hover[0].data["widget"], "op:curvature_circle");
  const std::string help = hover[0].data["help"];
  EXPECT_NE(help.find("curve"), std::string::npos) << help;
  EXPECT_NE(help.find("a point on the curve"), std::string::npos) << help;
  EXPECT_EQ(layer.view(0).help, help);
  rig.hover("tab:Diffgeo");
  EXPECT_NE(layer.view(0).help.find("require that objects be selected first"), std::string::npos);
  rig.rest();
  EXPECT_EQ(layer.view(0).help, "");
  EXPECT_EQ(events_of(rig.last, "hover").back().data["widget"], nullptr);
  EXPECT_NE(describe_inputs(*OperationRegistry::builtin().find("circle")).find(" — or — "),
            std::string::npos);
}

TEST(InteractionPip, HoverPreviewIsNeverACommand) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("k");
  rig.select("P");
  rig.open(Menu::Diffgeo);
  const std::string hash = state_hash(c);
  const std::size_t size = c.size(), position = c.undo_position();
  rig.hover("op:curvature_circle");
  const auto preview = events_of(rig.last, "preview");
  ASSERT_EQ(preview.size(), 1u);
  const auto& d = preview[0].data;
  EXPECT_EQ(d["op"], "curvature_circle");
  EXPECT_EQ(d["command"], J::parse(R"({"op":"curvature_circle","curve":"k","point":"P"})"));
  EXPECT_EQ(d["kind"], "circle");
  EXPECT_EQ(d["defined"], true);
  EXPECT_TRUE(d.contains("radius"));
  // Staying on the button does not recompute; moving to another one does.
  rig.pen(*rig.widget_tip("op:curvature_circle"), false);
  EXPECT_TRUE(events_of(rig.last, "preview").empty());
  rig.hover("op:torsion");
  ASSERT_EQ(events_of(rig.last, "preview").size(), 1u);
  EXPECT_EQ(events_of(rig.last, "preview")[0].data["kind"], "scalar");
  rig.rest();
  EXPECT_EQ(events_of(rig.last, "preview").back().data["widget"], nullptr);
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_EQ(state_hash(c), hash);
  EXPECT_EQ(c.size(), size);
  EXPECT_EQ(c.undo_position(), position);
}

TEST(InteractionPip, PreviewShowsWhyItCannotBeBuilt) {
  Construction c;
  curve_scene(c);
  exec(c, R"({"op":"point","id":"Q","at":[3,3,3]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("k");
  rig.select("Q");  // not on the curve
  rig.open(Menu::Diffgeo);
  rig.hover("op:frenet_frame");
  const auto p = events_of(rig.last, "preview");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].data["error"].get<std::string>().find("on the curve"), std::string::npos)
      << p[0].data.dump();
  rig.press("op:frenet_frame");
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_NE(layer.view(0).status.find("on the curve"), std::string::npos);
}

TEST(InteractionPip, PressingBuildsFromTheSelectionAndClearsIt) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("P");  // order across kinds does not matter
  rig.select("k");
  rig.press("op:tangent");
  ASSERT_EQ(rig.log.commands.size(), 1u);
  EXPECT_EQ(rig.log.commands[0].command,
            J::parse(R"({"op":"tangent","curve":"k","point":"P","user":0})"));
  EXPECT_TRUE(layer.view(0).selection.empty());
  EXPECT_FALSE(layer.view(0).status_error);
  EXPECT_EQ(layer.view(0).status, "created obj1 (tangent)");
}

TEST(InteractionPip, OrderWithinAKindIsTheFieldOrder) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  for (const char* id : {"C", "A", "B"}) rig.select(id);
  rig.press("op:circle");
  EXPECT_EQ(rig.log.commands.back().command["through"], J::array({"C", "A", "B"}));
  for (const char* id : {"D", "B"}) rig.select(id);
  rig.press("op:line");
  EXPECT_EQ(rig.log.commands.back().command["through"], J::array({"D", "B"}));
}

// Regression (found by the synthesis closed loop): three selected points
// always filled `through`, so a circle by centre could not be built at all.
TEST(InteractionPip, CircleCenterButtonBuildsTheCircleByCentre) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  for (const char* id : {"A", "B", "C"}) rig.select(id);
  rig.open_menu_of("op:circle:center");
  rig.hover("op:circle:center");
  EXPECT_NE(layer.view(0).help.find(
                "Select: center (a point), point (a point), plane_point (a point)."),
            std::string::npos)
      << layer.view(0).help;
  rig.press("op:circle:center");
  ASSERT_EQ(rig.log.commands.size(), 1u) << layer.view(0).status;
  EXPECT_EQ(rig.log.commands.back().command,
            (J{{"op", "circle"}, {"center", "A"}, {"point", "B"}, {"plane_point", "C"}, {"user", 0}}));
  // Two points are not enough for it, and the message names only its inputs.
  for (const char* id : {"A", "B"}) rig.select(id);
  rig.press("op:circle:center");
  EXPECT_EQ(rig.log.commands.size(), 1u);
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_EQ(layer.view(0).status.find("through"), std::string::npos) << layer.view(0).status;
  // The plain button still takes three points as `through`.
  rig.select("C");
  rig.press("op:circle");
  EXPECT_TRUE(rig.log.commands.back().command.contains("through"));
}

TEST(InteractionPip, TooFewWrongOrTooManyInputsGiveAMessageAndNoCommand) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("op:circle");  // nothing selected
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_NE(layer.view(0).status.find("nothing is selected"), std::string::npos);
  rig.select("A");
  rig.select("B");
  rig.press("op:circle");  // too few
  EXPECT_NE(layer.view(0).status.find("selected: 2 points"), std::string::npos)
      << layer.view(0).status;
  rig.select("k");
  rig.press("op:line");  // wrong kind
  EXPECT_NE(layer.view(0).status.find("line needs"), std::string::npos);
  EXPECT_NE(layer.view(0).status.find("2 points and 1 curve"), std::string::npos)
      << layer.view(0).status;
  rig.select("k");
  rig.select("C");
  rig.press("op:line");  // too many
  EXPECT_NE(layer.view(0).status.find("3 points"), std::string::npos);
  EXPECT_TRUE(rig.log.commands.empty());
  EXPECT_EQ(layer.view(0).selection.size(), 3u);  // kept, so the student can fix it
  const auto status = events_of(rig.log, "status");
  ASSERT_GE(status.size(), 4u);
  EXPECT_EQ(status.back().data["error"], true);
}

TEST(InteractionPip, AlternativesAndBacktracking) {
  Construction c;
  curve_scene(c);
  exec(c, R"({"op":"line","id":"ax","through":["A","D"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  // circle by centre, point, plane point needs the alternative's three points:
  // three points always mean `through`, the first alternative.
  for (const char* id : {"A", "B", "C"}) rig.select(id);
  rig.press("op:circle");
  EXPECT_TRUE(rig.log.commands.back().command.contains("through"));
  // sphere by centre and point
  rig.select("A");
  rig.select("B");
  rig.press("op:sphere");
  EXPECT_EQ(rig.log.commands.back().command,
            J::parse(R"({"op":"sphere","center":"A","point":"B","user":0})"));
  // revolve: profile (any curve, lines too) and axis (a line), axis selected first.
  rig.select("ax");
  rig.select("k");
  rig.press("op:revolve");
  const auto& r = rig.log.commands.back().command;
  EXPECT_EQ(r["op"], "revolve");
  EXPECT_EQ(r["profile"], "k");
  EXPECT_EQ(r["axis"], "ax");
  EXPECT_EQ(r["angle"], 360.0);  // the angle slider's value
}

TEST(InteractionPip, ChoicesOfNamedFieldsHaveTheirOwnButtons) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("k");
  rig.press("op:project:xz");
  EXPECT_EQ(rig.log.commands.back().command,
            J::parse(R"({"op":"project","object":"k","onto":"xz","user":0})"));
  exec(c, R"({"op":"plane","id":"pl","through":["A","B","C"]})");
  rig.select("D");
  rig.select("pl");
  rig.press("op:project");
  EXPECT_EQ(rig.log.commands.back().command["onto"], "pl");
}

TEST(InteractionPip, GridsOfPointsAreSelectedRowByRow) {
  Construction c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      add_point(c, name("G", i, j), Vec3(0.2 * i, 0.2 * j, 0.05 * ((i * j) % 2)));
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:row");  // nothing selected
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_NE(layer.view(0).status.find("Row: select"), std::string::npos);
  // 3 x 3 without rows: a square grid.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rig.select(name("G", i, j));
  rig.press("op:interpolate_surface");
  EXPECT_EQ(rig.log.commands.back().command["through"],
            J::parse(R"([["G00","G01","G02"],["G10","G11","G12"],["G20","G21","G22"]])"));
  // 2 rows of 3 with Row marks.
  for (const char* id : {"G00", "G01", "G02"}) rig.select(id);
  rig.press("sys:row");
  EXPECT_EQ(layer.view(0).row_ends, std::vector<std::size_t>{3});
  for (const char* id : {"G10", "G11", "G12"}) rig.select(id);
  rig.press("op:nurbs_surface");
  EXPECT_EQ(rig.log.commands.back().command["control"],
            J::parse(R"([["G00","G01","G02"],["G10","G11","G12"]])"));
  // 5 points, no rows: the message says how.
  const std::size_t n = rig.log.commands.size();
  for (const char* id : {"G00", "G01", "G02", "G10", "G11"}) rig.select(id);
  rig.press("op:nurbs_surface");
  EXPECT_EQ(rig.log.commands.size(), n);
  EXPECT_NE(layer.view(0).status.find("Row button"), std::string::npos);
  // Deselecting the point before a row end moves the row end with it.
  rig.press("sys:deselect");
  for (const char* id : {"G00", "G01"}) rig.select(id);
  rig.press("sys:row");
  rig.select("G10");
  rig.select("G01");
  EXPECT_EQ(layer.view(0).row_ends, std::vector<std::size_t>{1});
}

TEST(InteractionPip, PointModeAndUndoRedoButtons) {
  Construction c;
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:undo");
  EXPECT_EQ(layer.view(0).status, "nothing to undo");
  EXPECT_TRUE(layer.view(0).status_error);
  rig.press("sys:redo");
  EXPECT_EQ(layer.view(0).status, "nothing to redo");
  rig.press("sys:point");
  ASSERT_EQ(events_of(rig.last, "mode").size(), 1u);
  EXPECT_EQ(events_of(rig.last, "mode")[0].data["point_mode"], true);
  rig.click(Vec3(0, 0, 0));
  EXPECT_EQ(c.size(), 1u);
  rig.press("sys:undo");
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(rig.log.commands.back().command, J::parse(R"({"op":"undo"})"));
  rig.press("sys:redo");
  EXPECT_EQ(c.size(), 1u);
  rig.press("sys:point");
  EXPECT_FALSE(layer.view(0).point_mode);
}

TEST(InteractionPip, DeleteAndDeselect) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:delete");
  EXPECT_TRUE(layer.view(0).status_error);
  EXPECT_TRUE(rig.log.commands.empty());
  // B first: k depends on B and P on k, so all three go with B's delete, and
  // k is gone when its turn comes.
  rig.select("B");
  rig.select("k");
  rig.press("sys:delete");
  EXPECT_FALSE(c.find("k"));
  EXPECT_FALSE(c.find("P"));
  EXPECT_FALSE(c.find("B"));
  ASSERT_EQ(rig.log.commands.size(), 1u);
  EXPECT_EQ(rig.log.commands[0].command, J::parse(R"({"op":"delete","id":"B"})"));
  EXPECT_EQ(layer.view(0).status, "deleted 3 objects");
  EXPECT_TRUE(layer.view(0).selection.empty());
  // k first, then B: two commands.
  rig.press("sys:undo");
  rig.select("k");
  rig.select("B");
  rig.press("sys:delete");
  ASSERT_EQ(rig.log.commands.size(), 4u);
  EXPECT_EQ(rig.log.commands[2].command, J::parse(R"({"op":"delete","id":"k"})"));
  EXPECT_EQ(rig.log.commands[3].command, J::parse(R"({"op":"delete","id":"B"})"));
  rig.select("A");
  rig.press("sys:deselect");
  EXPECT_TRUE(layer.view(0).selection.empty());
}

TEST(InteractionPip, FrenetToggleCreatesHidesAndShowsTheFrame) {
  Construction c;
  curve_scene(c);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:frenet");
  EXPECT_TRUE(layer.view(0).status_error);
  rig.select("k");
  rig.select("P");
  rig.press("sys:frenet");
  ASSERT_EQ(rig.log.commands.size(), 1u);
  EXPECT_EQ(rig.log.commands[0].command["op"], "frenet_frame");
  const std::string id = c.objects().back().definition.id;
  EXPECT_TRUE(c.find(id)->definition.attributes.visible);
  EXPECT_EQ(layer.view(0).selection.size(), 2u);  // kept: the next press toggles
  rig.press("sys:frenet");
  EXPECT_FALSE(c.find(id)->definition.attributes.visible);
  EXPECT_EQ(rig.log.commands.back().command, J::parse(R"({"op":"set","id":")" + id +
                                                          R"(","visible":false})"));
  rig.press("sys:frenet");
  EXPECT_TRUE(c.find(id)->definition.attributes.visible);
  const auto f = events_of(rig.log, "frenet");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].data["visible"], false);
}

TEST(InteractionPip, NextPartCyclesTheIndex) {
  Construction c;
  exec(c, R"({"op":"point","id":"O","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"X","at":[1,0,0]})");
  exec(c, R"({"op":"sphere","id":"s","center":"O","radius":0.5})");
  exec(c, R"({"op":"line","id":"l","through":["O","X"]})");
  exec(c, R"({"op":"intersect","id":"I","of":["s","l"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:next");
  EXPECT_TRUE(layer.view(0).status_error);
  const Vec3 before = std::get<PointValue>(*c.find("I")->evaluation.value).point;
  rig.select("I");
  rig.press("sys:next");
  EXPECT_EQ(rig.log.commands.back().command, J::parse(R"({"op":"set","id":"I","index":1})"));
  const Vec3 after = std::get<PointValue>(*c.find("I")->evaluation.value).point;
  EXPECT_NEAR((before + after).norm(), 0, 1e-12);  // the other end of the diameter
}

TEST(InteractionPip, LayersButtons) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.press("sys:layer_assign");
  EXPECT_TRUE(layer.view(0).status_error);
  rig.press("sys:layer_next");
  rig.press("sys:layer_next");
  EXPECT_EQ(layer.view(0).active_layer, 2);
  rig.press("sys:layer_prev");
  EXPECT_EQ(layer.view(0).active_layer, 1);
  rig.select("A");
  rig.press("sys:layer_assign");
  EXPECT_EQ(rig.log.commands.back().command, J::parse(R"({"op":"set","id":"A","layer":1})"));
  rig.press("sys:point");
  rig.click(Vec3(0.5, 0, 0));
  EXPECT_EQ(rig.log.commands.back().command["layer"], 1);
  rig.press("sys:point");
  rig.press("sys:layer_hide");
  EXPECT_EQ(layer.view(0).hidden_layers, std::vector<int64_t>{1});
  EXPECT_FALSE(layer.pick(0, Vec3(0, 0, 0)));  // hidden in this user's view
  const auto ev = events_of(rig.last, "layer");
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].data["hidden"], J::array({1}));
  rig.press("sys:layer_hide");
  EXPECT_TRUE(layer.pick(0, Vec3(0, 0, 0)));
  for (int i = 0; i < 9; ++i) rig.press("sys:layer_next");
  EXPECT_EQ(layer.view(0).active_layer, 0);  // 1 + 9 = 10 = 0 (layers 0..9, cyclic)
}

TEST(InteractionPip, SlidersSetTheSelectedHelixLive) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0,0,1]})");
  exec(c, R"({"op":"point","id":"P","at":[0.2,0,0]})");
  exec(c, R"({"op":"line","id":"ax","through":["A","B"]})");
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.open(Menu::Transform);
  // No selection: the slider only sets the value for new objects.
  const auto at = [&](double f) { return *rig.widget_tip("slider:parameter", f); };
  rig.move_to(at(0.75));
  rig.pen(at(0.75), true);
  rig.pen(at(0.75), false);
  EXPECT_DOUBLE_EQ(layer.view(0).slider_values["parameter"], 0.05);  // -0.1 + 0.75 * 0.2
  EXPECT_TRUE(rig.log.commands.empty());
  rig.select("ax");
  rig.select("P");
  rig.press("op:helix");
  const auto& h = rig.log.commands.back().command;
  EXPECT_EQ(h["parameter"], 0.05);
  EXPECT_EQ(h["angle"], 360.0);
  const std::string id = c.objects().back().definition.id;
  // Selected helix: dragging the angle slider sets it live, one command per step.
  rig.select(id);
  const std::size_t n = rig.log.commands.size();
  const auto angle = [&](double f) { return *rig.widget_tip("slider:angle", f); };
  rig.move_to(angle(0.2));
  rig.pen(angle(0.2), true);
  for (int i = 1; i <= 10; ++i) rig.pen(angle(0.2 + 0.02 * i), true);
  rig.pen(angle(0.4), false);
  ASSERT_GT(rig.log.commands.size(), n + 3);
  for (std::size_t i = n; i < rig.log.commands.size(); ++i) {
    EXPECT_EQ(rig.log.commands[i].command["op"], "set");
    EXPECT_EQ(rig.log.commands[i].command["id"], id);
  }
  const double final_angle = rig.log.commands.back().command["angle"];
  EXPECT_DOUBLE_EQ(final_angle, 15.0 * (1 + std::llround(0.4 * 95)));
  EXPECT_DOUBLE_EQ(layer.view(0).slider_values["angle"], final_angle);
  // Selecting an object shows its values on the sliders.
  rig.select(id);  // deselect
  exec(c, R"({"op":"helix","id":"H2","axis":"ax","point":"P","parameter":0.07,"angle":90})");
  rig.select("H2");
  EXPECT_DOUBLE_EQ(layer.view(0).slider_values["parameter"], 0.07);
  EXPECT_DOUBLE_EQ(layer.view(0).slider_values["angle"], 90);
}

TEST(InteractionPip, SliderValuesAreExactDecimals) {
  for (const SliderSpec& s : slider_specs())
    for (int64_t k = s.min_step; k <= s.max_step; ++k) {
      const double v = s.value(k);
      EXPECT_EQ(s.step_of(v), k);
      EXPECT_EQ(json::parse(json(v).dump()).get<double>(), v);
    }
  EXPECT_EQ(slider_specs()[0].value(7), 0.007);
  EXPECT_EQ(slider_specs()[0].value(-33), -0.033);
}

}  // namespace

namespace {

// docs/interaction.md lists every button by its label (its tables are what
// `c3d ops --markdown` makes: test_operation_docs.cpp compares them whole).
TEST(InteractionPip, DocsListEveryButton) {
  std::ifstream in(std::string(C3D_SOURCE_DIR) + "/docs/interaction.md");
  ASSERT_TRUE(in) << "docs/interaction.md";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const c3d::interaction::PipLayout layout;
  for (c3d::Menu m : layout.bar()) {
    EXPECT_NE(doc.find("### " + std::string(c3d::menu_name(m))), std::string::npos);
    for (const auto& b : layout.buttons(m)) {
      const std::string row = "| " + b.label + " | " +
                              c3d::interaction::describe_inputs(*b.op, b.choice, b.alternative) +
                              " |";
      EXPECT_NE(doc.find(row), std::string::npos) << row;
    }
  }
}

}  // namespace
