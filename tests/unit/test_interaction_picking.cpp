// Picking: distances to every kind, the nearest object within the radius,
// points before other kinds, ties by creation order, the grid agreeing with a
// brute-force search, and the index following moves, deletes and undo.
#include <gtest/gtest.h>

#include <cmath>

#include "c3d/core/interaction/picking.h"
#include "interaction_test_support.h"

namespace {

using namespace c3d;
using namespace c3d::interaction;
using c3d::itest::exec;

int slot_of(const Construction& c, const char* id) { return c.find(id)->slot; }

TEST(InteractionPicking, NearestPointWithinTheRadius) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0.03,0,0]})");
  PickIndex index(0.025);
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.01, 0, 0))->id, "A");
  EXPECT_EQ(index.nearest(Vec3(0.02, 0.001, 0))->id, "B");
  EXPECT_NEAR(index.nearest(Vec3(0.02, 0, 0))->distance, 0.01, 1e-15);
  EXPECT_FALSE(index.nearest(Vec3(0.0, 0.03, 0)));  // 3 cm from A: outside 2.5 cm
  EXPECT_EQ(index.within(Vec3(0.015, 0, 0)).size(), 2u);
}

TEST(InteractionPicking, PointsComeBeforeOtherKinds) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0]})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"]})");
  PickIndex index;
  index.sync(c);
  // 2 cm from A, 0.1 mm from the line: the point wins.
  const auto h = index.nearest(Vec3(0.02, 0.0001, 0));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->id, "A");
  // Away from the points the line is picked.
  EXPECT_EQ(index.nearest(Vec3(0.5, 0.01, 0))->id, "l");
  // Curves before surfaces: a line in a plane is picked, not the plane.
  exec(c, R"({"op":"point","id":"C","at":[0,1,0]})");
  exec(c, R"({"op":"plane","id":"p","through":["A","B","C"]})");
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.5, 0.01, 0.001))->id, "l");
  EXPECT_EQ(index.nearest(Vec3(0.3, 0.3, 0.001))->id, "p");
  const auto all = index.within(Vec3(0.02, 0.0001, 0));
  ASSERT_EQ(all.size(), 3u);  // points, curves, surfaces
  EXPECT_EQ(all[0].id, "A");
  EXPECT_EQ(all[1].id, "l");
  EXPECT_EQ(all[2].id, "p");
}

TEST(InteractionPicking, TiesGoToTheOlderObject) {
  Construction c;
  exec(c, R"({"op":"point","id":"P2","at":[0,0,0]})");   // created first
  exec(c, R"({"op":"point","id":"P1","at":[0,0,0]})");   // same place
  exec(c, R"({"op":"point","id":"Q","at":[0.02,0,0]})");
  exec(c, R"({"op":"point","id":"R","at":[-0.02,0,0]})");
  PickIndex index;
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0, 0.001, 0))->id, "P2");
  // 1.5 cm from P1 and P2, 2.5 cm from Q and R: the older of the two nearest.
  EXPECT_EQ(index.nearest(Vec3(0, 0.0, 0.015))->id, "P2");
  exec(c, R"({"op":"delete","id":"P2"})");
  exec(c, R"({"op":"delete","id":"P1"})");
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0, 0.001, 0))->id, "Q");  // equidistant from Q and R
  // Two equal lines: the first.
  exec(c, R"({"op":"point","id":"U","at":[-1,0,1]})");
  exec(c, R"({"op":"point","id":"V","at":[1,0,1]})");
  exec(c, R"({"op":"line","id":"m","through":["U","V"]})");
  exec(c, R"({"op":"line","id":"k","through":["U","V"]})");
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.0, 0.01, 1))->id, "m");
}

TEST(InteractionPicking, DistancesOfEveryKind) {
  Construction c;
  exec(c, R"({"op":"point","id":"O","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"X","at":[0.2,0,0]})");
  exec(c, R"({"op":"point","id":"Y","at":[0,0.2,0]})");
  exec(c, R"({"op":"point","id":"Z","at":[0,0,0.2]})");
  exec(c, R"({"op":"circle","id":"k","center":"O","point":"X","plane_point":"Y"})");
  exec(c, R"({"op":"sphere","id":"s","center":"O","point":"Z"})");
  exec(c, R"({"op":"plane","id":"p","through":["O","X","Y"]})");
  exec(c, R"({"op":"line","id":"l","through":["O","Z"]})");
  exec(c, R"({"op":"point","id":"C1","at":[1,0,0]})");
  exec(c, R"({"op":"point","id":"C2","at":[1.2,0.2,0.1]})");
  exec(c, R"({"op":"point","id":"C3","at":[1.4,0,0.2]})");
  exec(c, R"({"op":"point","id":"C4","at":[1.6,0.1,0]})");
  exec(c, R"({"op":"interpolate","id":"cv","through":["C1","C2","C3","C4"]})");
  exec(c, R"({"op":"point","id":"K1","at":[3,0,0]})");
  exec(c, R"({"op":"point","id":"K2","at":[3.5,0.4,0.3]})");
  exec(c, R"({"op":"cuboid","id":"box","corner":"K1","opposite":"K2"})");
  PickIndex index(0.025);
  index.sync(c);
  const Vec3 q(0.05, 0.1, 0.03);
  // circle of radius 0.2 in z = 0
  const double rho = std::hypot(0.05, 0.1);
  EXPECT_NEAR(*index.distance(slot_of(c, "k"), q), std::hypot(0.03, 0.2 - rho), 1e-12);
  EXPECT_NEAR(*index.distance(slot_of(c, "s"), q), 0.2 - q.norm(), 1e-12);
  EXPECT_NEAR(*index.distance(slot_of(c, "p"), q), 0.03, 1e-12);
  EXPECT_NEAR(*index.distance(slot_of(c, "l"), q), std::hypot(0.05, 0.1), 1e-12);
  // Plane: outside its pick disc the distance grows.
  EXPECT_NEAR(*index.distance(slot_of(c, "p"), Vec3(0.7, 0, 0)), 0.2, 1e-12);
  // Curve: the polyline agrees with the kernel's nearest point within 1 mm.
  const auto cv = std::get<CurveValue>(*c.find("cv")->evaluation.value).curve;
  for (double s : {0.1, 0.35, 0.6, 0.9}) {
    const Vec3 on = cv->point(cv->first_parameter() + s * (cv->last_parameter() - cv->first_parameter()));
    const Vec3 probe = on + Vec3(0, 0, 0.01);
    const double exact = (cv->nearest_point(probe) - probe).norm();
    EXPECT_NEAR(*index.distance(slot_of(c, "cv"), probe), exact, 1e-3) << s;
  }
  // Solid: the distance to the box's boundary.
  EXPECT_NEAR(*index.distance(slot_of(c, "box"), Vec3(3.2, 0.2, 0.31)), 0.01, 1e-9);
  EXPECT_NEAR(*index.distance(slot_of(c, "box"), Vec3(3.2, 0.2, 0.15)), 0.15, 1e-9);
  // Scalars have no proxy.
  exec(c, R"({"op":"distance","id":"d","of":["O","X"]})");
  index.sync(c);
  EXPECT_FALSE(index.distance(slot_of(c, "d"), q));
}

TEST(InteractionPicking, SurfacesAndFramesArePickable) {
  Construction c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c3d::itest::add_point(c, c3d::itest::name("G", i, j), Vec3(0.3 * i, 0.3 * j, 0.05 * ((i + j) % 2)));
  exec(c, R"({"op":"interpolate_surface","id":"S","through":[["G00","G01","G02"],["G10","G11","G12"],["G20","G21","G22"]]})");
  PickIndex index;
  index.sync(c);
  const auto s = std::get<SurfaceValue>(*c.find("S")->evaluation.value).surface;
  const ParameterBounds b = s->bounds();
  const Vec3 on = s->point(0.37 * b.u1 + 0.63 * b.u0, 0.41 * b.v1 + 0.59 * b.v0);
  auto hit = index.nearest(on + Vec3(0, 0, 0.005));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, "S");
  EXPECT_NEAR(hit->distance, 0.005, 1e-3);
  // A Frenet frame is picked along its axes, beyond the point's radius.
  exec(c, R"({"op":"point","id":"A","at":[2,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[2,1,0]})");
  exec(c, R"({"op":"point","id":"C","at":[3,1,0]})");
  exec(c, R"({"op":"circle","id":"k","through":["A","B","C"]})");
  exec(c, R"({"op":"point_on","id":"P","object":"k","near":[2,0,0]})");
  exec(c, R"({"op":"frenet_frame","id":"F","curve":"k","point":"P"})");
  index.sync(c);
  const auto& f = std::get<FrameValue>(*c.find("F")->evaluation.value);
  EXPECT_EQ(index.nearest(f.origin + 0.06 * f.binormal)->id, "F");
  // Near the origin: the points there (A and P at the same place: the older, A).
  EXPECT_EQ(index.nearest(f.origin + 0.005 * f.binormal)->id, "A");
}

TEST(InteractionPicking, HiddenUndefinedAndFilteredObjectsAreNotPicked) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[0,0,0],"layer":2})");
  exec(c, R"({"op":"point","id":"C","at":[0.01,0,0],"visible":false})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"]})");  // undefined: equal points
  PickIndex index;
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.01, 0, 0))->id, "A");
  PickFilter f;
  f.hidden_layers = {0};
  EXPECT_EQ(index.nearest(Vec3(0.01, 0, 0), f)->id, "B");
  f.hidden_layers = {0, 2};
  EXPECT_FALSE(index.nearest(Vec3(0.01, 0, 0), f));
  PickFilter lines;
  lines.kinds = KindSet{Kind::Line};
  EXPECT_FALSE(index.nearest(Vec3(0.0, 0, 0), lines));
  exec(c, R"({"op":"set","id":"C","visible":true})");
  index.sync(c);
  EXPECT_EQ(index.within(Vec3(0.01, 0, 0)).front().id, "C");
}

TEST(InteractionPicking, IndexFollowsMovesDeletesAndUndo) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[0,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[1,0,0]})");
  exec(c, R"({"op":"midpoint","id":"M","of":["A","B"]})");
  PickIndex index;
  EXPECT_EQ(index.sync(c), 3u);
  EXPECT_EQ(index.sync(c), 0u);  // nothing changed: nothing rebuilt
  EXPECT_EQ(index.nearest(Vec3(0.5, 0, 0))->id, "M");
  exec(c, R"({"op":"move","id":"A","to":[0,2,0]})");
  EXPECT_EQ(index.sync(c), 2u);  // A and M
  EXPECT_FALSE(index.nearest(Vec3(0.5, 0, 0)));
  EXPECT_EQ(index.nearest(Vec3(0.5, 1, 0))->id, "M");
  exec(c, R"({"op":"delete","id":"A"})");
  index.sync(c);
  EXPECT_FALSE(index.nearest(Vec3(0.5, 1, 0)));
  exec(c, R"({"op":"undo"})");
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.5, 1, 0))->id, "M");
  exec(c, R"({"op":"undo"})");
  index.sync(c);
  EXPECT_EQ(index.nearest(Vec3(0.5, 0, 0))->id, "M");
}

TEST(InteractionPicking, LongObjectsAreTestedOutsideTheGrid) {
  Construction c;
  exec(c, R"({"op":"point","id":"A","at":[-50,0,0]})");
  exec(c, R"({"op":"point","id":"B","at":[50,3,7]})");
  exec(c, R"({"op":"line","id":"l","through":["A","B"]})");
  PickIndex index;
  index.sync(c);
  EXPECT_GE(index.stats().large, 1u);
  const Vec3 on = Vec3(-50, 0, 0) + 0.3 * Vec3(100, 3, 7);
  EXPECT_EQ(index.nearest(on + Vec3(0, 0.01, 0))->id, "l");
}

// The grid gives exactly what testing every object gives.
TEST(InteractionPicking, GridAgreesWithBruteForce) {
  Construction c;
  uint64_t seed = 12345;
  auto rnd = [&seed] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return double(seed >> 11) / double(uint64_t(1) << 53);
  };
  for (int i = 0; i < 60; ++i) {
    const double x = rnd(), y = rnd(), z = rnd() * 0.5;
    c3d::itest::add_point(c, c3d::itest::name("P", i), Vec3(x, y, z));
  }
  for (int i = 0; i < 20; ++i) {
    const std::string a = c3d::itest::name("P", 3 * i), b = c3d::itest::name("P", 3 * i + 1),
                      d = c3d::itest::name("P", 3 * i + 2);
    c.apply(nlohmann::json{{"op", "line"}, {"through", {a, b}}});
    c.apply(nlohmann::json{{"op", "circle"}, {"through", {a, b, d}}});
  }
  PickIndex index(0.03);
  index.sync(c);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 q(rnd() * 1.2 - 0.1, rnd() * 1.2 - 0.1, rnd() * 0.7 - 0.1);
    std::optional<std::tuple<int, double, int>> best;
    for (const ObjectView& o : c.objects()) {
      const auto d = index.distance(o.slot, q);
      if (!d || *d > 0.03) continue;
      const int cls = o.evaluation.kind == Kind::Point ? 0 : 1;  // points, lines, circles
      std::tuple<int, double, int> key{cls, *d, o.slot};
      if (!best || key < *best) best = key;
    }
    const auto h = index.nearest(q);
    ASSERT_EQ(h.has_value(), best.has_value()) << k;
    if (h) {
      ++hits;
      EXPECT_EQ(h->slot, std::get<2>(*best));
    }
  }
  EXPECT_GT(hits, 100);
}

}  // namespace
