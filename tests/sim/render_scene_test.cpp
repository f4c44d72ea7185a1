// The construction scene builder: what each kind of object becomes, the mesh
// cache (remeshing only what changed), highlight and selection looks, previews.
#include <gtest/gtest.h>

#include <memory>

#include "c3d/core/construction.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"
#include "c3d/sim/render/view_presets.h"
#include "test_helpers.h"

namespace c3d::sim::render {
namespace {

const char* kScene = R"({"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [0.3, 0, 0]}
{"op": "point", "id": "C", "at": [0, 0.3, 0]}
{"op": "circle", "id": "k", "through": ["A", "B", "C"]}
{"op": "point", "id": "D", "at": [0, 0, 0.3]}
{"op": "sphere", "id": "s", "center": "D", "point": "A"}
{"op": "plane", "id": "E", "through": ["A", "B", "C"]}
)";

std::size_t count_pixels(const Image& im, auto pred) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (pred(im.at(x, y))) ++n;
  return n;
}

bool is_white(const uint8_t* p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; }
bool is_gold(const uint8_t* p) { return p[0] > 150 && p[1] > 100 && p[0] > p[1] + 20 && p[2] < 80; }

TEST(RenderScene, EveryObjectKindOfTheSceneIsDrawnAndStatsCountThem) {
  Construction c;
  test::run_scene(c, kScene);
  ConstructionSceneBuilder b;
  Scene s = b.build(c, {});
  EXPECT_EQ(b.last_stats().objects, 7u);
  EXPECT_EQ(b.last_stats().meshes_built, 7u);
  EXPECT_GT(s.triangle_count(), 1000u);
  EXPECT_EQ(s.labels.size(), 4u);  // the four points
  // The plane is transparent.
  bool transparent = false;
  for (const auto& m : s.meshes) transparent |= m.pass == Pass::Transparent && m.color.a < 0.5f;
  EXPECT_TRUE(transparent);
}

TEST(RenderScene, ObjectsAreRemeshedOnlyWhenTheyChange) {
  Construction c;
  test::run_scene(c, kScene);
  ConstructionSceneBuilder b;
  Scene first = b.build(c, {});
  Scene again = b.build(c, {});
  EXPECT_EQ(b.last_stats().meshes_built, 0u);
  EXPECT_EQ(b.last_stats().meshes_reused, 7u);
  EXPECT_EQ(first.meshes.front().mesh, again.meshes.front().mesh);  // the same shared mesh
  // Moving D changes D and the sphere only.
  test::apply(c, R"({"op": "move", "id": "D", "to": [0, 0, 0.25]})");
  b.build(c, {});
  EXPECT_EQ(b.last_stats().meshes_built, 2u);
  EXPECT_EQ(b.last_stats().meshes_reused, 5u);
  // Undo brings back the old evaluation objects: the same numbers, built again once.
  test::apply(c, R"({"op": "undo"})");
  b.build(c, {});
  EXPECT_EQ(b.last_stats().meshes_built, 2u);
}

TEST(RenderScene, HighlightIsAWhiteWireframeAndSelectionGold) {
  Construction c;
  test::run_scene(c, kScene);
  ConstructionSceneBuilder b;
  const Camera cam = frame_construction(c, Intrinsics::from_vertical_fov(45, 320, 240));
  auto r = make_osmesa_renderer();
  DisplayState plain;
  plain.options.labels = false;
  DisplayState lit = plain;
  lit.highlight = {"s"};
  lit.selection = {"E"};  // its rim and two diameters
  const Image a = r->render(b.build(c, plain), cam);
  const Image h = r->render(b.build(c, lit), cam);
  EXPECT_GT(count_pixels(h, is_white), count_pixels(a, is_white) + 200);
  EXPECT_GT(count_pixels(h, is_gold), count_pixels(a, is_gold) + 100);
  if (std::getenv("C3D_RENDER_DEBUG")) write_png(h, "/tmp/highlight_selection.png");
  // The white pixels lie where the sphere is drawn: within its projected disc.
  Vec2 center;
  ASSERT_TRUE(cam.project(Vec3(0, 0, 0.3), center));
  std::size_t inside = 0, total = 0;
  const double radius_px = 0.3 * cam.intrinsics.fx / cam.to_camera(Vec3(0, 0, 0.3)).z() * 1.2;
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x)
      if (is_white(h.at(x, y)) && !is_white(a.at(x, y))) {
        ++total;
        if ((Vec2(x, y) - center).norm() < radius_px) ++inside;
      }
  ASSERT_GT(total, 0u);
  EXPECT_GT(double(inside) / double(total), 0.95);
}

TEST(RenderScene, PreviewIsDrawnDashedInTheUsersColourAndNotAsAnObject) {
  Construction c;
  test::run_scene(c, kScene);
  auto eval = std::make_shared<const Evaluation>(
      c.preview(nlohmann::json::parse(R"({"op": "line", "through": ["B", "C"]})")));
  ASSERT_TRUE(eval->defined());
  ConstructionSceneBuilder b;
  DisplayState d;
  d.previews.push_back({1, "line B C", eval});
  Scene s = b.build(c, d);
  EXPECT_EQ(b.last_stats().objects, 7u);
  bool dashed = false;
  for (const auto& m : s.meshes)
    dashed |= m.style == MeshStyle::Dashed && m.color.b > 0.6f && m.color.r < 0.2f;  // user 1 blue
  EXPECT_TRUE(dashed);
}

TEST(RenderScene, FalseColourCurvatureGivesPerVertexColours) {
  Construction c;
  test::run_scene(c, R"({"op": "point", "id": "P00", "at": [0, 0, 0]}
{"op": "point", "id": "P01", "at": [0, 1, 0]}
{"op": "point", "id": "P10", "at": [1, 0, 0]}
{"op": "point", "id": "P11", "at": [1, 1, 0.5]}
{"op": "nurbs_surface", "id": "S", "control": [["P00", "P01"], ["P10", "P11"]]}
)");
  ConstructionSceneBuilder b;
  DisplayState d;
  d.options.surface_coloring = SurfaceColoring::Gaussian;
  Scene s = b.build(c, d);
  bool colored = false;
  for (const auto& m : s.meshes) colored |= !m.mesh->colors.empty();
  EXPECT_TRUE(colored);
  // A bilinear patch z = 0.5 u v has K < 0 everywhere: every vertex is blue-ish.
  for (const auto& m : s.meshes)
    for (const auto& col : m.mesh->colors) EXPECT_GE(col.b, col.r);
}

TEST(RenderScene, CurvatureCombHasOneHairPerSampleOnCurvesAndNoneOnLines) {
  Construction c;
  test::run_scene(c, kScene);
  ConstructionSceneBuilder b;
  DisplayState d;
  d.options.curvature_comb = true;
  Scene s = b.build(c, d);
  std::size_t comb_segments = 0;
  for (const auto& l : s.lines)
    if (l.segments && l.width == 1.0f && l.pass == Pass::Opaque) comb_segments += l.segments->size() / 2;
  EXPECT_GT(comb_segments, 100u);  // circle k: hairs plus the envelope
}

TEST(RenderScene, UndefinedObjectsAreLeftOutWithoutThrowing) {
  Construction c;
  test::run_scene(c, R"({"op": "point", "id": "A", "at": [0, 0, 0]}
{"op": "point", "id": "B", "at": [1, 0, 0]}
{"op": "line", "id": "l", "through": ["A", "B"]}
)");
  test::apply(c, R"({"op": "move", "id": "B", "to": [0, 0, 0]})");  // l is undefined now
  ConstructionSceneBuilder b;
  EXPECT_NO_THROW(b.build(c, {}));
  EXPECT_EQ(b.last_stats().objects, 2u);
}

TEST(RenderScene, FramingShowsTheWholeConstruction) {
  Construction c;
  test::run_scene(c, kScene);
  const Camera cam = frame_construction(c, Intrinsics::from_vertical_fov(45, 320, 240));
  const BBox box = construction_bounds(c);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? box.max.x() : box.min.x(), (i & 2) ? box.max.y() : box.min.y(),
                      (i & 4) ? box.max.z() : box.min.z());
    Vec2 px;
    ASSERT_TRUE(cam.project(corner, px));
    EXPECT_GE(px.x(), 0);
    EXPECT_LE(px.x(), 320);
    EXPECT_GE(px.y(), 0);
    EXPECT_LE(px.y(), 240);
  }
}

TEST(RenderScene, UsersObjectsPensAndHmdsInTheirColoursAndTheViewersHmdLeftOut) {
  Construction c;
  test::run_scene(c, R"({"op": "point", "id": "A", "at": [0, 0, 0], "user": 0}
{"op": "point", "id": "B", "at": [0.2, 0, 0], "user": 1}
{"op": "point", "id": "G", "at": [0.4, 0, 0], "user": 2, "color": "#00ff00"}
)");
  DisplayState d;
  for (int64_t u : {0, 1}) {
    interaction::UserView v;
    v.user = u;
    v.color = u == 0 ? "#d62728" : "#1f77b4";
    interaction::Pose p;
    p.position = Vec3(0.3 * u, -0.5, 0.3);
    v.pen = p;
    v.viewpoint = interaction::Pose{Vec3(0.3 * u, -0.9, 0.4), Eigen::Quaterniond::Identity()};
    d.users.push_back(v);
  }
  d.viewer = 0;
  ConstructionSceneBuilder b;
  const Scene s = b.build(c, d);
  auto count = [&](const char* hex) {
    const Color want = Color::from_hex(hex);
    std::size_t n = 0;
    for (const auto& m : s.meshes) n += m.color == want;
    return n;
  };
  // Red: A, pen 0 (user 0's HMD is the viewer's: not drawn); blue: B, pen 1, HMD 1; green: G's own colour.
  EXPECT_EQ(count("#d62728"), 2u);
  EXPECT_EQ(count("#1f77b4"), 3u);
  EXPECT_EQ(count("#00ff00"), 1u);
  d.viewer.reset();  // an observer sees both HMDs
  const Scene o = b.build(c, d);
  std::size_t red = 0;
  for (const auto& m : o.meshes) red += m.color == Color::from_hex("#d62728");
  EXPECT_EQ(red, 3u);
}

TEST(RenderScene, PipCameraSeesTheWholePanelUprightAndHmdCameraLooksAlongMinusZ) {
  interaction::Pose pip;
  pip.position = Vec3(0.2, -0.4, 0.3);
  pip.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec3(1, 0.2, 0).normalized()));
  const Camera cam = pip_camera(pip, Intrinsics::from_vertical_fov(60, 640, 360));
  Vec2 tl, br, c;
  ASSERT_TRUE(cam.project(pip.to_world(Vec3(-0.17, 0.12, 0)), tl));
  ASSERT_TRUE(cam.project(pip.to_world(Vec3(0.17, -0.12, 0)), br));
  ASSERT_TRUE(cam.project(pip.position, c));
  EXPECT_NEAR(c.x(), 319.5, 1e-6);
  EXPECT_NEAR(c.y(), 179.5, 1e-6);
  EXPECT_GT(tl.x(), 0);   // the panel's top-left corner is at the image's top left
  EXPECT_GT(tl.y(), 0);
  EXPECT_LT(br.x(), 640);
  EXPECT_LT(br.y(), 360);
  EXPECT_LT(tl.x(), br.x());
  EXPECT_LT(tl.y(), br.y());
  interaction::Pose hmd;
  hmd.position = Vec3(0, -0.9, 0.35);
  hmd.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()));  // -z to +y
  const Camera h = hmd_camera(hmd, Intrinsics::from_vertical_fov(60, 64, 48));
  EXPECT_NEAR((h.forward() - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  Vec2 above;
  ASSERT_TRUE(h.project(Vec3(0, 0, 0.6), above));
  EXPECT_LT(above.y(), 23.5);  // world up is image up
}

}  // namespace
}  // namespace c3d::sim::render
