// Every operation of the registry built with pen and PIP alone: the inputs
// are selected by pointing and clicking, the button is found in its menu (the
// bar scrolled as needed) and pressed; the command is the operation's and the
// object is defined. Points (point, point_on) are made in point mode.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::itest;

/// Inputs of every operation, in one scene.
const char* const kScene = R"(
{"op":"point","id":"A","at":[0,0,0]}
{"op":"point","id":"B","at":[0.4,0,0]}
{"op":"point","id":"C","at":[0.4,0.4,0]}
{"op":"point","id":"D","at":[0.1,0.3,0.3]}
{"op":"point","id":"E","at":[0.2,0.1,0.25]}
{"op":"line","id":"lAB","through":["A","B"]}
{"op":"line","id":"lAC","through":["A","C"]}
{"op":"line","id":"lDE","through":["D","E"]}
{"op":"plane","id":"pABC","through":["A","B","C"]}
{"op":"circle","id":"k1","center":"A","point":"B","plane_point":"C"}
{"op":"point","id":"F","at":[1.2,0,0]}
{"op":"point","id":"G","at":[1.4,0,0]}
{"op":"point","id":"H","at":[1.2,0.3,0]}
{"op":"circle","id":"k2","center":"F","point":"G","plane_point":"H"}
{"op":"point","id":"Q1","at":[2,0,0]}
{"op":"point","id":"Q2","at":[2.3,0.2,0.1]}
{"op":"point","id":"Q3","at":[2.6,0,0.3]}
{"op":"point","id":"Q4","at":[2.9,0.3,0.2]}
{"op":"interpolate","id":"cv","through":["Q1","Q2","Q3","Q4"]}
{"op":"point_on","id":"Pc","object":"cv","near":[2.45,0.1,0.2]}
{"op":"point","id":"S0","at":[0,2,0]}
{"op":"sphere","id":"sp","center":"S0","radius":0.3}
{"op":"point_on","id":"Ps","object":"sp","near":[1,2,0]}
{"op":"point","id":"T","at":[0.3,2,0.2]}
{"op":"line","id":"lT","through":["Ps","T"]}
{"op":"point","id":"S1","at":[0.1,2,0]}
{"op":"point","id":"S2","at":[0,2.1,0]}
{"op":"plane","id":"pS","through":["S0","S1","S2"]}
{"op":"point","id":"K1","at":[3,2,0]}
{"op":"point","id":"K2","at":[3.3,2.3,0.3]}
{"op":"cuboid","id":"box","corner":"K1","opposite":"K2"}
{"op":"point","id":"K3","at":[3.3,2.3,0.35]}
{"op":"sphere","id":"ball","center":"K3","radius":0.15}
{"op":"point","id":"Z0","at":[1,1,0]}
{"op":"point","id":"Z1","at":[1,1,0.5]}
{"op":"point","id":"Z2","at":[1.2,1,0]}
{"op":"line","id":"lz","through":["Z0","Z1"]}
{"op":"point","id":"N00","at":[0,4,0]}
{"op":"point","id":"N01","at":[0.2,4,0.05]}
{"op":"point","id":"N02","at":[0.4,4,0]}
{"op":"point","id":"N10","at":[0,4.2,0.05]}
{"op":"point","id":"N11","at":[0.2,4.2,0.15]}
{"op":"point","id":"N12","at":[0.4,4.2,0.05]}
{"op":"point","id":"N20","at":[0,4.4,0]}
{"op":"point","id":"N21","at":[0.2,4.4,0.05]}
{"op":"point","id":"N22","at":[0.4,4.4,0]}
{"op":"point","id":"M00","at":[0,6,0.04]}
{"op":"point","id":"M01","at":[0,6.2,0]}
{"op":"point","id":"M02","at":[0,6.4,-0.04]}
{"op":"point","id":"M10","at":[0.2,6,0]}
{"op":"point","id":"M11","at":[0.2,6.2,0]}
{"op":"point","id":"M12","at":[0.2,6.4,0]}
{"op":"point","id":"M20","at":[0.4,6,-0.04]}
{"op":"point","id":"M21","at":[0.4,6.2,0]}
{"op":"point","id":"M22","at":[0.4,6.4,0.04]}
{"op":"nurbs_surface","id":"saddle","control":[["M00","M01","M02"],["M10","M11","M12"],["M20","M21","M22"]],"degree_u":2,"degree_v":2}
{"op":"point_on","id":"Pm","object":"saddle","near":[0.22,6.21,0]}
{"op":"midpoint","id":"Mc","of":["Pc","K2"]}
{"op":"line","id":"lPK","through":["Pc","K3"]}
)";

const std::vector<std::string> kGrid = {"N00", "N01", "N02", "N10", "N11",
                                        "N12", "N20", "N21", "N22"};

struct Case {
  std::vector<std::string> select;
  std::string button;  // "" = "op:<name>"
};

const std::map<std::string, Case>& cases() {
  static const std::map<std::string, Case> m = {
      // 2D
      {"line", {{"A", "B"}}},
      {"circle", {{"A", "B", "C"}}},
      {"ellipse", {{"A", "B", "E"}}},
      {"common_tangent", {{"k1", "k2"}}},
      // 3D
      {"plane", {{"A", "B", "C"}}},
      {"sphere", {{"A", "B"}}},
      {"cylinder", {{"A", "B", "C"}}},
      {"cone", {{"D", "A", "B"}}},
      {"cuboid", {{"A", "E"}}},
      {"bspline", {{"Q1", "Q2", "Q3", "Q4"}}},
      {"locus_surface", {{"lPK", "Pc"}}},
      {"interpolate", {{"A", "B", "C"}}},
      {"nurbs_surface", {kGrid}},
      {"interpolate_surface", {kGrid}},
      {"union", {{"box", "ball"}}},
      {"difference", {{"box", "ball"}}},
      {"intersection", {{"box", "ball"}}},
      // Construct
      {"midpoint", {{"A", "B"}}},
      {"locus", {{"Mc", "Pc"}}},
      {"symmetry_plane", {{"A", "B"}}},
      {"plane_normal_to_line", {{"lAB", "E"}}},
      {"line_normal_to_plane", {{"pABC", "E"}}},
      {"angle_bisector", {{"lAB", "lAC"}}},
      {"tangent", {{"cv", "Pc"}}},
      {"surface_normal", {{"sp", "Ps"}}},
      {"tangent_plane", {{"sp", "Ps"}}},
      // Intersect
      {"intersect", {{"lDE", "pABC"}}},
      {"slice", {{"sp", "pS"}}},
      // Transform
      {"helix", {{"lz", "Z2"}}},
      {"helical_sweep", {{"lz", "lDE"}}},
      {"general_sweep", {{"cv", "k2"}}},
      {"revolve", {{"cv", "lz"}}},
      {"project", {{"cv"}, "op:project:xy"}},
      // Diffgeo
      {"frenet_frame", {{"cv", "Pc"}}},
      {"curvature_center", {{"cv", "Pc"}}},
      {"curvature_circle", {{"cv", "Pc"}}},
      {"curvature_plane", {{"cv", "Pc"}}},
      {"normal_plane", {{"cv", "Pc"}}},
      {"rectifying_plane", {{"cv", "Pc"}}},
      {"curvature_axis", {{"cv", "Pc"}}},
      {"meusnier_point", {{"cv", "Pc"}}},
      {"osculating_sphere", {{"cv", "Pc"}}},
      {"curvature", {{"cv", "Pc"}}},
      {"torsion", {{"cv", "Pc"}}},
      {"curvature_radius", {{"cv", "Pc"}}},
      {"principal_curvatures", {{"sp", "Ps"}}},
      {"surface_frame", {{"sp", "Ps"}}},
      {"meusnier_sphere", {{"sp", "Ps", "lT"}}},
      {"dupin_indicatrix", {{"sp", "Ps"}}},
      {"normal_section", {{"sp", "Ps", "lT"}}},
      {"osculating_paraboloid", {{"sp", "Ps"}}},
      {"asymptotic_directions", {{"saddle", "Pm"}}},
      // Measure
      {"distance", {{"A", "B"}}},
      {"angle", {{"lAB", "lAC"}}},
      {"length", {{"cv"}}},
      {"area", {{"sp"}}},
      {"volume", {{"box"}}},
  };
  return m;
}

std::vector<std::string> menu_operations() {
  std::vector<std::string> out;
  for (const auto& op : OperationRegistry::builtin().all())
    if (op->menu != Menu::Points) out.push_back(op->name);
  return out;
}

class EveryOperation : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOperation, IsBuiltWithPenAndPip) {
  const std::string& name = GetParam();
  auto it = cases().find(name);
  ASSERT_NE(it, cases().end()) << "no pen+PIP case for '" << name << "': add one";
  Construction c;
  std::istringstream scene(kScene);
  for (std::string line; std::getline(scene, line);)
    if (!line.empty()) exec(c, line);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  for (const std::string& id : it->second.select) {
    rig.select(id);
    if (::testing::Test::HasFatalFailure()) return;
  }
  ASSERT_EQ(layer.view(0).selection, it->second.select);
  const std::string hash = state_hash(c);
  rig.press(it->second.button.empty() ? "op:" + name : it->second.button);
  ASSERT_EQ(rig.log.commands.size(), 1u) << layer.view(0).status;
  const auto& cmd = rig.log.commands[0].command;
  EXPECT_EQ(cmd["op"], name);
  EXPECT_EQ(cmd["user"], 0);
  const ObjectView o = c.objects().back();
  EXPECT_EQ(o.definition.op->name, name);
  EXPECT_TRUE(o.evaluation.defined()) << name << ": " << o.evaluation.reason << " " << cmd.dump();
  EXPECT_FALSE(layer.view(0).status_error) << layer.view(0).status;
  // The PIP's undo takes it back exactly.
  rig.press("sys:undo");
  EXPECT_EQ(state_hash(c), hash);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryOperation, ::testing::ValuesIn(menu_operations()),
                         [](const auto& info) { return info.param; });

TEST(EveryOperationCoverage, OneMenuOfEachBuildsAnObject) {
  std::set<Menu> menus;
  for (const auto& [name, c] : cases()) menus.insert(OperationRegistry::builtin().find(name)->menu);
  const PipLayout layout;
  for (Menu m : layout.bar())
    if (m != Menu::Tools) EXPECT_TRUE(menus.count(m)) << menu_name(m);  // Tools: the user's own
}

TEST(EveryOperationCoverage, PointsByPointModeOnCurvesAndSurfaces) {
  Construction c;
  std::istringstream scene(kScene);
  for (std::string line; std::getline(scene, line);)
    if (!line.empty()) exec(c, line);
  InteractionLayer layer(c);
  Rig rig(layer);
  rig.start();
  rig.select("sp");
  rig.select("cv");
  rig.press("sys:point");
  rig.click(Vec3(0, 2.0, 0.31));           // near the sphere
  rig.click(Vec3(2.0, 0.0, 0.01));         // near the curve's start
  rig.click(Vec3(1.5, 1.5, 1.5));          // far from both
  ASSERT_EQ(rig.log.commands.size(), 3u);
  EXPECT_EQ(rig.log.commands[0].command["op"], "point_on");
  EXPECT_EQ(rig.log.commands[0].command["object"], "sp");
  EXPECT_EQ(rig.log.commands[1].command["object"], "cv");
  EXPECT_EQ(rig.log.commands[2].command["op"], "point");
}

}  // namespace
