// The construction graph: dragging free and glued points, rejected moves,
// undefined objects and their recovery, delete cascades, undo/redo, set,
// automatic and duplicate ids, preview.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using test::Scene;
using test::name;
using test::pt;

std::string move_cmd(const std::string& id, const Vec3& to) {
  nlohmann::json j = {{"op", "move"}, {"id", id}};
  j["to"] = nlohmann::json::array({to.x(), to.y(), to.z()});
  return j.dump();
}

/// Circumcentre of a, b, c (solved independently of the kernel's formula).
Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  Eigen::Matrix3d m;
  m.row(0) = 2 * (b - a).transpose();
  m.row(1) = 2 * (c - a).transpose();
  m.row(2) = n.transpose();
  return m.colPivHouseholderQr().solve(
      Vec3(b.squaredNorm() - a.squaredNorm(), c.squaredNorm() - a.squaredNorm(), n.dot(a)));
}

/// Expects `command` to be rejected with a message containing `text`, leaving
/// the construction exactly as it was.
void expect_rejected(Scene& s, const std::string& command, const std::string& text) {
  const std::string before = s.hash();
  const std::string text_before = construction_to_text(s.c);
  const bool could_undo = s.c.can_undo(), could_redo = s.c.can_redo();
  try {
    s.apply(command);
    ADD_FAILURE() << "accepted: " << command;
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
        << "message '" << e.what() << "' lacks '" << text << "' for " << command;
  }
  EXPECT_EQ(s.hash(), before) << command;
  EXPECT_EQ(construction_to_text(s.c), text_before) << command;
  EXPECT_EQ(s.c.can_undo(), could_undo);
  EXPECT_EQ(s.c.can_redo(), could_redo);
}

// ------------------------------------------------------------- dragging

TEST(Dragging, MovingAFreePointRecomputesItsDependentsExactly) {
  const Vec3 a(1, 0, 0), b(0, 2, 0), c(0, 0, 3), d(5, 5, 5);
  Scene s(pt("A", a) + pt("B", b) + pt("C", c) + pt("D", d) +
          R"({"op":"midpoint","id":"M","of":["A","B"]})" "\n"
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"circle","id":"k","through":["A","B","C"]})" "\n"
          R"({"op":"distance","id":"dist","of":["A","B"]})" "\n"
          R"({"op":"midpoint","id":"N","of":["C","D"]})");
  const auto unrelated = s.json("N");
  const Vec3 a2(-1.5, 0.25, 2);
  const CommandOutcome out = s.apply(move_cmd("A", a2));
  EXPECT_EQ(out.id, "A");
  EXPECT_EQ(s.point("A"), a2);
  EXPECT_EQ(s.point("M"), Vec3(0.5 * (a2 + b)));  // bit for bit
  EXPECT_EQ(s.vec("l", "from"), a2);
  EXPECT_EQ(s.vec("l", "to"), b);
  EXPECT_VEC_NEAR(s.vec("l", "direction"), (b - a2).normalized(), 1e-16);
  EXPECT_VEC_NEAR(s.vec("k", "center"), circumcenter(a2, b, c), 1e-12);
  EXPECT_NEAR(s.num("k", "radius"), (a2 - circumcenter(a2, b, c)).norm(), 1e-12);
  EXPECT_EQ(s.value("dist"), (a2 - b).norm());
  EXPECT_EQ(s.json("N"), unrelated);
}

TEST(Dragging, GluedPointStaysOnItsCircle) {
  const Vec3 a(1, 0, 0), b(0, 2, 0), c(0, 0, 3);
  Scene s(pt("A", a) + pt("B", b) + pt("C", c) +
          R"({"op":"circle","id":"k","through":["A","B","C"]})" "\n"
          R"({"op":"point_on","id":"G","object":"k","near":[1,1,1]})" "\n"
          R"({"op":"tangent","id":"t","curve":"k","point":"G"})");
  auto on_circle = [&](const Vec3& target) {
    const Vec3 o = s.vec("k", "center"), n = s.vec("k", "normal"), g = s.point("G");
    const double r = s.num("k", "radius");
    EXPECT_NEAR((g - o).norm(), r, 1e-12);
    EXPECT_NEAR((g - o).dot(n), 0.0, 1e-12);
    // ... at the circle's point nearest to where it was dragged.
    const Vec3 in_plane = (target - o) - (target - o).dot(n) * n;
    EXPECT_VEC_NEAR(g, o + r * in_plane.normalized(), 1e-12);
    EXPECT_TRUE(s.defined("t")) << s.reason("t");
    EXPECT_VEC_NEAR(s.point("t"), g, 0);
  };
  const Vec3 to(4, -3, 2);
  s.apply(move_cmd("G", to));
  on_circle(to);
  s.apply(move_cmd("A", {2, -1, 0.5}));  // the circle changes: G follows it
  on_circle(to);
  s.apply(move_cmd("C", {-1, 1, 4}));
  on_circle(to);
}

TEST(Dragging, GluedPointStaysOnItsSphere) {
  Scene s(pt("C", {1, 2, 3}) + pt("P", {1, 2, 5}) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})" "\n"
          R"({"op":"point_on","id":"G","object":"s","near":[0,0,0]})");
  auto on_sphere = [&](const Vec3& target) {
    const Vec3 c = s.vec("s", "center"), g = s.point("G");
    EXPECT_NEAR((g - c).norm(), s.num("s", "radius"), 1e-9);
    EXPECT_VEC_NEAR(g, c + s.num("s", "radius") * (target - c).normalized(), 1e-9);
  };
  on_sphere({0, 0, 0});
  const Vec3 to(5, 5, -1);
  s.apply(move_cmd("G", to));
  on_sphere(to);
  s.apply(move_cmd("P", {1, 2, 7.5}));  // radius 4.5
  EXPECT_NEAR(s.num("s", "radius"), 4.5, 1e-15);
  on_sphere(to);
  s.apply(move_cmd("C", {0, 1, 2}));
  on_sphere(to);
}

TEST(Dragging, GluedPointStaysOnItsBSpline) {
  Scene s(pt("P0", {0, 0, 0}) + pt("P1", {1, 2, 0}) + pt("P2", {2, -1, 1}) +
          pt("P3", {3, 1, 2}) + pt("P4", {4, 0, 0}) +
          R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3","P4"]})" "\n"
          R"({"op":"point_on","id":"G","object":"c","t":0.4})");
  auto on_curve = [&](const Vec3& target) {
    const CurvePtr curve = as_curve(s.value_of("c"));
    const Vec3 g = s.point("G");
    EXPECT_LT((curve->point(curve->nearest_parameter(g)) - g).norm(), 1e-10);
    // No sampled point of the curve is nearer to where G was dragged.
    double best = 1e300;
    for (int i = 0; i <= 5000; ++i) best = std::min(best, (curve->point(i / 5000.0) - target).norm());
    EXPECT_LE((g - target).norm(), best + 1e-12);
  };
  const Vec3 to(2.5, 1.5, 2);
  s.apply(move_cmd("G", to));
  on_curve(to);
  s.apply(move_cmd("P2", {2, 3, -1}));
  on_curve(to);
  s.apply(move_cmd("P4", {5, 1, 1}));
  on_curve(to);
}

TEST(Dragging, MovingANonPointObjectIsRejectedAndChangesNothing) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}) + pt("C", {0, 1, 0}) +
          R"({"op":"circle","id":"k","through":["A","B","C"]})" "\n"
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"sphere","id":"s","center":"A","radius":1})" "\n"
          R"({"op":"cuboid","id":"b","corner":"A","opposite":"C"})");
  expect_rejected(s, R"({"op":"move","id":"k","to":[1,1,1]})",
                  "'k' is a circle made by 'circle'; only free and glued points can be moved");
  expect_rejected(s, R"({"op":"move","id":"l","to":[1,1,1]})", "only free and glued points");
  expect_rejected(s, R"({"op":"move","id":"s","to":[1,1,1]})", "only free and glued points");
  expect_rejected(s, R"({"op":"move","id":"b","to":[1,1,1]})", "only free and glued points");
  expect_rejected(s, R"({"op":"move","id":"nope","to":[1,1,1]})", "no object has the id 'nope'");
  expect_rejected(s, R"({"op":"move","id":"A"})", "missing field 'to'");
  expect_rejected(s, R"({"op":"move","id":"A","to":[1,1]})", "field 'to'");
  expect_rejected(s, R"({"op":"move","id":"A","to":[1,1,1],"speed":2})", "unknown field 'speed'");
}

// ------------------------------------------------ undefined and recovery

TEST(Undefined, LineThroughCoincidingPointsBecomesUndefinedAndRecovers) {
  const Vec3 a(1, 2, 3), b(4, -1, 2);
  Scene s(pt("A", a) + pt("B", b) + pt("C", {0, 5, -2}) +
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"point_on","id":"G","object":"l","near":[3,3,3]})" "\n"
          R"({"op":"plane_normal_to_line","id":"e","line":"l","point":"G"})" "\n"
          R"({"op":"distance","id":"d","of":["C","e"]})" "\n"
          R"({"op":"midpoint","id":"M","of":["A","B"]})");
  const std::string text_before = construction_to_text(s.c);
  s.apply(move_cmd("B", a));
  EXPECT_FALSE(s.defined("l"));
  EXPECT_EQ(s.reason("l"), "its two points coincide, so no line is defined");
  EXPECT_EQ(s.json("l")["kind"], "line");
  EXPECT_FALSE(s.json("l").contains("direction"));
  EXPECT_FALSE(s.json("l").contains("bbox"));
  EXPECT_FALSE(s.defined("G"));
  EXPECT_EQ(s.reason("G"), "its input 'l' is undefined");
  EXPECT_FALSE(s.defined("e"));
  EXPECT_EQ(s.reason("e"), "its input 'l' is undefined");
  EXPECT_FALSE(s.defined("d"));
  EXPECT_EQ(s.reason("d"), "its input 'e' is undefined");
  EXPECT_EQ(s.json("d")["kind"], "scalar");
  EXPECT_TRUE(s.defined("M"));
  EXPECT_EQ(s.point("M"), a);

  // A new object on an undefined input is created, undefined.
  s.apply(R"({"op":"tangent","id":"t","curve":"l","point":"G"})");
  EXPECT_FALSE(s.defined("t"));
  EXPECT_EQ(s.reason("t"), "its input 'l' is undefined");

  s.apply(move_cmd("B", b));
  for (const char* id : {"l", "G", "e", "d", "t"}) EXPECT_TRUE(s.defined(id)) << id;
  s.apply(R"({"op":"delete","id":"t"})");
  EXPECT_EQ(construction_to_text(s.c), text_before);  // the same values, bit for bit
}

TEST(Undefined, CircleThroughPointsMovedOntoALineRecovers) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}) + pt("C", {0, 1, 0}) +
          R"({"op":"circle","id":"k","through":["A","B","C"]})" "\n"
          R"({"op":"point_on","id":"G","object":"k","near":[2,2,0]})" "\n"
          R"({"op":"length","id":"len","of":"k"})");
  const auto g = s.json("G"), len = s.json("len");
  s.apply(move_cmd("C", {2, 0, 0}));
  EXPECT_FALSE(s.defined("k"));
  EXPECT_NE(s.reason("k").find("collinear"), std::string::npos);
  EXPECT_FALSE(s.defined("G"));
  EXPECT_FALSE(s.defined("len"));
  s.apply(move_cmd("C", {0, 1, 0}));
  EXPECT_EQ(s.json("G"), g);
  EXPECT_EQ(s.json("len"), len);
}

// --------------------------------------------------------------- delete

TEST(Delete, RemovesTheObjectAndEveryDependentAndKeepsTheRest) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}) + pt("C", {0, 1, 0}) + pt("D", {3, 3, 3}) +
          R"({"op":"line","id":"l","through":["A","B"]})" "\n"
          R"({"op":"midpoint","id":"M","of":["B","C"]})" "\n"
          R"({"op":"point_on","id":"G","object":"l","near":[0.5,1,0]})" "\n"
          R"({"op":"circle","id":"k","through":["G","C","D"]})" "\n"
          R"({"op":"sphere","id":"s","center":"D","radius":1})" "\n"
          R"({"op":"distance","id":"dist","of":["M","s"]})");
  const auto m = s.json("M"), dist = s.json("dist");
  const CommandOutcome out = s.apply(R"({"op":"delete","id":"A"})");
  EXPECT_EQ(out.id, "A");
  std::vector<std::string> removed = out.ids;
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{"A", "G", "k", "l"}));
  for (const char* id : {"A", "l", "G", "k"}) EXPECT_FALSE(s.c.find(id)) << id;
  std::vector<std::string> live;
  for (const auto& o : s.c.objects()) live.push_back(o.definition.id);
  EXPECT_EQ(live, (std::vector<std::string>{"B", "C", "D", "M", "s", "dist"}));
  EXPECT_EQ(s.c.size(), 6u);
  EXPECT_EQ(s.json("M"), m);
  EXPECT_EQ(s.json("dist"), dist);
  // The id of a deleted object is free again.
  s.apply(pt("A", {9, 9, 9}));
  EXPECT_EQ(s.point("A"), Vec3(9, 9, 9));
  EXPECT_FALSE(s.c.find("l"));
  expect_rejected(s, R"({"op":"delete","id":"l"})", "no object has the id 'l'");
}

// ------------------------------------------------------------ undo, redo

const std::vector<std::string> kSequence = {
    R"({"op":"point","id":"A","at":[0,0,0]})",
    R"({"op":"point","id":"B","at":[2,0,0]})",
    R"({"op":"point","at":[0,3,1]})",
    R"({"op":"circle","id":"k","through":["A","B","obj1"]})",
    R"({"op":"point_on","id":"G","object":"k","near":[5,5,5]})",
    R"({"op":"sphere","id":"s","center":"A","point":"B"})",
    R"({"op":"move","id":"B","to":[3,1,0]})",
    R"({"op":"set","id":"s","radius":1.5})",
    R"({"op":"move","id":"G","to":[-4,0,0]})",
    R"({"op":"delete","id":"obj1"})",
    R"({"op":"point","at":[1,1,1]})",
    R"({"op":"set","id":"A","visible":false,"layer":2})",
};

TEST(UndoRedo, UndoAndRedoRestoreTheStateBeforeAndAfterEachCommand) {
  Scene s;
  std::vector<std::string> before, after;
  for (const auto& cmd : kSequence) {
    before.push_back(s.hash());
    s.apply(cmd);
    after.push_back(s.hash());
    EXPECT_NE(after.back(), before.back()) << cmd;
  }
  for (std::size_t i = kSequence.size(); i-- > 0;) {
    ASSERT_TRUE(s.c.can_undo());
    s.apply(R"({"op":"undo"})");
    EXPECT_EQ(s.hash(), before[i]) << "undo of " << kSequence[i];
  }
  EXPECT_FALSE(s.c.can_undo());
  for (std::size_t i = 0; i < kSequence.size(); ++i) {
    ASSERT_TRUE(s.c.can_redo());
    s.apply(R"({"op":"redo"})");
    EXPECT_EQ(s.hash(), after[i]) << "redo of " << kSequence[i];
  }
  EXPECT_FALSE(s.c.can_redo());
  // Undo then redo of a single step in the middle of the history.
  s.apply(R"({"op":"undo"})");
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before[kSequence.size() - 2]);
  s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.hash(), after[kSequence.size() - 2]);
}

TEST(UndoRedo, UndoingTheWholeSequenceReturnsToAnEmptyConstruction) {
  const std::string empty = state_hash(Construction{});
  Scene s;
  for (const auto& cmd : kSequence) s.apply(cmd);
  const std::string full = s.hash();
  const std::string full_text = construction_to_text(s.c);
  while (s.c.can_undo()) s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.c.size(), 0u);
  EXPECT_TRUE(s.c.objects().empty());
  EXPECT_EQ(s.hash(), empty);
  EXPECT_EQ(construction_to_text(s.c), "{\"objects\": []}\n");
  while (s.c.can_redo()) s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.hash(), full);
  EXPECT_EQ(construction_to_text(s.c), full_text);
}

TEST(UndoRedo, ANewCommandAfterUndoDropsTheRedoBranch) {
  Scene s;
  for (const auto& cmd : kSequence) s.apply(cmd);
  s.apply(R"({"op":"undo"})");
  s.apply(R"({"op":"undo"})");
  EXPECT_TRUE(s.c.can_redo());
  s.apply(R"({"op":"point","id":"Z","at":[7,7,7]})");
  EXPECT_FALSE(s.c.can_redo());
  EXPECT_EQ(s.c.undo_position(), kSequence.size() - 1);
  expect_rejected(s, R"({"op":"redo"})", "nothing to redo");
  s.apply(R"({"op":"undo"})");
  EXPECT_FALSE(s.c.find("Z"));
  s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.point("Z"), Vec3(7, 7, 7));
}

TEST(UndoRedo, UndoOfDeleteRestoresEverythingExactly) {
  Scene s;
  for (std::size_t i = 0; i + 3 < kSequence.size(); ++i) s.apply(kSequence[i]);
  const std::string before = s.hash(), text = construction_to_text(s.c);
  s.apply(R"({"op":"delete","id":"A"})");  // takes k, G, s with it
  EXPECT_FALSE(s.c.find("k"));
  EXPECT_FALSE(s.c.find("s"));
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before);
  EXPECT_EQ(construction_to_text(s.c), text);
  // The restored objects are live again: dragging still works through them.
  s.apply(move_cmd("A", {0.5, 0, 0}));
  EXPECT_TRUE(s.defined("G"));
  EXPECT_NEAR((s.point("G") - s.vec("k", "center")).norm(), s.num("k", "radius"), 1e-12);
}

TEST(UndoRedo, UndoRestoresTheAutomaticIdCounter) {
  Scene s;
  EXPECT_EQ(s.apply(R"({"op":"point","at":[0,0,0]})").id, "obj1");
  EXPECT_EQ(s.apply(R"({"op":"point","at":[1,0,0]})").id, "obj2");
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.apply(R"({"op":"point","at":[2,0,0]})").id, "obj2");
  EXPECT_EQ(s.point("obj2"), Vec3(2, 0, 0));
}

TEST(UndoRedo, UndoAndRedoWithNothingToStepAreRejected) {
  Scene s;
  expect_rejected(s, R"({"op":"undo"})", "nothing to undo");
  expect_rejected(s, R"({"op":"redo"})", "nothing to redo");
  s.apply(R"({"op":"point","at":[0,0,0]})");
  expect_rejected(s, R"({"op":"redo"})", "nothing to redo");
  expect_rejected(s, R"({"op":"undo","steps":2})", "unknown field 'steps'");
}

// ------------------------------------------------------------------ set

TEST(Set, RadiusOfASphereMovesItsDependentsAndUndoes) {
  Scene s(pt("C", {1, 1, 1}) + R"({"op":"sphere","id":"s","center":"C","radius":2})" "\n"
          R"({"op":"point_on","id":"G","object":"s","near":[1,1,10]})" "\n"
          R"({"op":"volume","id":"v","of":"s"})");
  const std::string before = s.hash();
  s.apply(R"({"op":"set","id":"s","radius":3})");
  EXPECT_EQ(s.num("s", "radius"), 3.0);
  EXPECT_VEC_NEAR(s.point("G"), Vec3(1, 1, 4), 1e-9);
  EXPECT_NEAR(s.value("v"), 4.0 / 3.0 * M_PI * 27, 1e-12);
  const std::string after = s.hash();
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before);
  EXPECT_EQ(s.num("s", "radius"), 2.0);
  s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.hash(), after);
}

TEST(Set, RadiusReplacesTheThroughPointAlternative) {
  Scene s(pt("C", {0, 0, 0}) + pt("P", {0, 0, 2}) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})" "\n"
          R"({"op":"cylinder","id":"z","axis":["C","P"],"point":"P"})");
  EXPECT_FALSE(s.defined("z"));  // P is on the axis
  s.apply(R"({"op":"set","id":"s","radius":5})");
  s.apply(R"({"op":"set","id":"z","radius":0.5})");
  EXPECT_TRUE(s.defined("z")) << s.reason("z");
  EXPECT_NEAR(s.num("z", "volume"), M_PI * 0.25 * 2, 1e-9);
  s.apply(move_cmd("P", {0, 0, 7}));
  EXPECT_EQ(s.num("s", "radius"), 5.0);  // no longer depends on P
  EXPECT_NEAR(s.num("z", "volume"), M_PI * 0.25 * 7, 1e-9);  // still on its axis
}

TEST(Set, UndoOfSetRestoresTheDependencyOnTheDroppedInput) {
  Scene s(pt("C", {0, 0, 0}) + pt("P", {0, 0, 2}) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})" "\n"
          R"({"op":"volume","id":"v","of":"s"})");
  s.apply(R"({"op":"set","id":"s","radius":5})");
  s.apply(R"({"op":"undo"})");
  s.apply(move_cmd("P", {0, 3, 0}));  // the sphere follows P again
  EXPECT_EQ(s.num("s", "radius"), 3.0);
  EXPECT_NEAR(s.value("v"), 4.0 / 3.0 * M_PI * 27, 1e-12);
  s.apply(R"({"op":"undo"})");  // the move
  EXPECT_EQ(s.num("s", "radius"), 2.0);
  s.apply(R"({"op":"redo"})");
  EXPECT_EQ(s.num("s", "radius"), 3.0);
  // Redo of the set: independent of P again; deleting P keeps the sphere.
  Scene t(pt("C", {0, 0, 0}) + pt("P", {0, 0, 2}) +
          R"({"op":"sphere","id":"s","center":"C","point":"P"})");
  t.apply(R"({"op":"set","id":"s","radius":5})");
  t.apply(R"({"op":"undo"})");
  t.apply(R"({"op":"redo"})");
  t.apply(R"({"op":"delete","id":"P"})");
  ASSERT_TRUE(t.c.find("s"));
  EXPECT_EQ(t.num("s", "radius"), 5.0);
  t.apply(R"({"op":"undo"})");  // P back
  t.apply(R"({"op":"undo"})");  // the set undone: s depends on P once more
  t.apply(R"({"op":"delete","id":"P"})");
  EXPECT_FALSE(t.c.find("s"));
}

TEST(Set, DegreeOfABSpline) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 1, 2}, {4, 0, 0}};
  std::string scene;
  for (int i = 0; i < 5; ++i) scene += pt(name("P", i), p[i]);
  scene += R"({"op":"bspline","id":"c","control":["P0","P1","P2","P3","P4"]})" "\n";
  scene += R"({"op":"distance","id":"d","of":["P2","c"]})";
  Scene s(scene);
  EXPECT_GT(s.value("d"), 0.1);  // a cubic does not pass through its control points
  s.apply(R"({"op":"set","id":"c","degree":1})");
  EXPECT_LT(s.value("d"), 1e-12);  // its control polygon does
  s.apply(R"({"op":"set","id":"c","degree":4})");
  EXPECT_GT(s.value("d"), 0.1);
  expect_rejected(s, R"({"op":"set","id":"c","degree":5})", "degree 5 needs at least 6");
  expect_rejected(s, R"({"op":"set","id":"c","degree":0})", "out of range");
  expect_rejected(s, R"({"op":"set","id":"c","degree":2.5})", "expected an integer");
}

TEST(Set, IndexOfACommonTangentSwitchesTheTangent) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {5, 0, 0}) + pt("RA", {1, 0, 0}) + pt("RB", {7, 0, 0}) +
          pt("Y", {0, 1, 0}) +
          R"({"op":"circle","id":"k1","center":"A","point":"RA","plane_point":"Y"})" "\n"
          R"({"op":"circle","id":"k2","center":"B","point":"RB","plane_point":"Y"})" "\n"
          R"({"op":"common_tangent","id":"t","circles":["k1","k2"]})" "\n"
          R"({"op":"common_tangent","id":"inner","circles":["k1","k2"],"index":2})");
  auto geometry = [&](const char* id) {
    auto j = s.json(id);
    j.erase("id");
    return j;
  };
  const auto outer = geometry("t");
  EXPECT_NE(outer, geometry("inner"));
  s.apply(R"({"op":"set","id":"t","index":2})");
  EXPECT_EQ(geometry("t"), geometry("inner"));
  expect_rejected(s, R"({"op":"set","id":"t","index":4})", "out of range");
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(geometry("t"), outer);
}

TEST(Set, VisibleLayerAndColourChangeAttributesAndUndo) {
  Scene s(pt("A", {1, 2, 3}));
  const std::string before = s.hash();
  s.apply(R"({"op":"set","id":"A","visible":false,"layer":3,"color":"#ff8000"})");
  const Attributes& a = s.c.find("A")->definition.attributes;
  EXPECT_FALSE(a.visible);
  EXPECT_EQ(a.layer, 3);
  EXPECT_EQ(a.color, std::optional<std::string>("#ff8000"));
  EXPECT_EQ(s.point("A"), Vec3(1, 2, 3));
  EXPECT_NE(s.hash(), before);
  s.apply(R"({"op":"undo"})");
  EXPECT_EQ(s.hash(), before);
  EXPECT_TRUE(s.c.find("A")->definition.attributes.visible);
  EXPECT_EQ(s.c.find("A")->definition.attributes.layer, 0);
}

TEST(Set, InvalidSetCommandsAreRejected) {
  Scene s(pt("A", {1, 2, 3}) + R"({"op":"sphere","id":"s","center":"A","radius":2})");
  expect_rejected(s, R"({"op":"set","id":"A","at":[0,0,0]})",
                  "'A' (op 'point') has no settable field 'at'");
  expect_rejected(s, R"({"op":"set","id":"s","center":"A"})", "has no settable field 'center'");
  expect_rejected(s, R"({"op":"set","id":"s"})", "needs at least one field");
  expect_rejected(s, R"({"op":"set","id":"s","radius":-1})", "out of range");
  expect_rejected(s, R"({"op":"set","id":"s","radius":"big"})", "expected a number");
  expect_rejected(s, R"({"op":"set","id":"s","visible":"no"})", "field 'visible'");
  expect_rejected(s, R"({"op":"set","id":"s","layer":-2})", "field 'layer'");
  expect_rejected(s, R"({"op":"set","id":"s","color":"red"})", "field 'color'");
  expect_rejected(s, R"({"op":"set","id":"q","radius":1})", "no object has the id 'q'");
}

// ------------------------------------------------------------------ ids

TEST(Ids, AutomaticIdsCountUpAndSkipTakenOnes) {
  Scene s;
  EXPECT_EQ(s.apply(R"({"op":"point","at":[0,0,0]})").id, "obj1");
  EXPECT_EQ(s.apply(R"({"op":"point","at":[1,0,0]})").id, "obj2");
  EXPECT_EQ(s.apply(R"({"op":"line","through":["obj1","obj2"]})").id, "obj3");
  EXPECT_EQ(s.apply(R"({"op":"point","id":"obj4","at":[2,0,0]})").id, "obj4");
  EXPECT_EQ(s.apply(R"({"op":"point","at":[3,0,0]})").id, "obj5");  // obj4 is taken
  EXPECT_EQ(s.apply(R"({"op":"point","id":"P","at":[3,0,0]})").id, "P");
  EXPECT_EQ(s.apply(R"({"op":"midpoint","of":["obj1","P"]})").id, "obj6");
  EXPECT_EQ(s.json("obj3")["op"], "line");
}

TEST(Ids, DuplicateIdsAreRejected) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {1, 0, 0}));
  expect_rejected(s, R"({"op":"point","id":"A","at":[5,5,5]})", "duplicate id 'A'");
  expect_rejected(s, R"({"op":"line","id":"B","through":["A","B"]})", "duplicate id 'B'");
  EXPECT_EQ(s.point("A"), Vec3(0, 0, 0));
}

TEST(Preview, EvaluatesWithoutChangingTheConstruction) {
  Scene s(pt("A", {0, 0, 0}) + pt("B", {2, 0, 0}));
  const std::string before = s.hash();
  const Evaluation e =
      s.c.preview(nlohmann::json::parse(R"({"op":"midpoint","id":"M","of":["A","B"]})"));
  ASSERT_TRUE(e.defined());
  EXPECT_EQ(std::get<PointValue>(*e.value).point, Vec3(1, 0, 0));
  EXPECT_EQ(s.hash(), before);
  EXPECT_FALSE(s.c.find("M"));
  EXPECT_THROW(s.c.preview(nlohmann::json::parse(R"({"op":"line","through":["A","Z"]})")),
               CommandError);
}

}  // namespace
}  // namespace c3d
