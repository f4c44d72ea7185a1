// The backends on hand-made scenes: camera conventions (OpenCV intrinsics and
// pose), pass order, textures, background, determinism, the null backend.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render {
namespace {

RenderMeshPtr square(float half, float z) {
  auto m = std::make_shared<RenderMesh>();
  m->positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  m->normals.assign(4, Eigen::Vector3f(0, 0, 1));
  m->triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

/// Looking down from 2 m above the origin, x to the right, y up in the image.
Camera top_camera(int w, int h) {
  return Camera::look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, Intrinsics::from_vertical_fov(60, w, h));
}

std::array<int, 3> pixel(const Image& im, int x, int y) {
  const uint8_t* p = im.at(x, y);
  return {p[0], p[1], p[2]};
}

TEST(RenderBackend, OsMesaDrawsAnUnlitSquareInItsColourAtTheImageCentre) {
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  Scene s;
  s.clear_color = {0, 0, 0, 1};
  s.meshes.push_back({.mesh = square(0.2f, 0), .color = {1, 0, 0, 1}, .lit = false});
  Image im = r->render(s, top_camera(64, 48));
  ASSERT_EQ(im.width, 64);
  ASSERT_EQ(im.height, 48);
  EXPECT_EQ(pixel(im, 32, 24), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(pixel(im, 1, 1), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(r->backend_name(), "osmesa");
  EXPECT_EQ(r->last_stats().triangles, 2u);
}

TEST(RenderBackend, ProjectionFollowsOpenCvPixelConventions) {
  // A point projected by Camera::project lands on the pixel the renderer fills.
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  Camera cam = top_camera(101, 81);
  cam.intrinsics.cx = 30;  // off-centre principal point
  cam.intrinsics.cy = 20;
  Scene s;
  s.clear_color = {0, 0, 0, 1};
  auto m = std::make_shared<RenderMesh>();
  const float x0 = 0.3f, y0 = 0.2f, e = 0.1f;
  m->positions = {{x0 - e, y0 - e, 0}, {x0 + e, y0 - e, 0}, {x0 + e, y0 + e, 0}, {x0 - e, y0 + e, 0}};
  m->triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back({.mesh = m, .color = {0, 1, 0, 1}, .lit = false});
  Image im = r->render(s, cam);
  Vec2 px;
  ASSERT_TRUE(cam.project(Vec3(x0, y0, 0), px));
  // The square's pixel centroid equals the projected centre.
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y)[1] > 128) {
        sx += x;
        sy += y;
        ++n;
      }
  ASSERT_GT(n, 10);
  EXPECT_NEAR(sx / n, px.x(), 0.5);
  EXPECT_NEAR(sy / n, px.y(), 0.5);
  // +x world is to the right, +y world up in this top view.
  EXPECT_GT(px.x(), cam.intrinsics.cx);
  EXPECT_LT(px.y(), cam.intrinsics.cy);
}

TEST(RenderBackend, TwoRendersOfOneSceneAreByteIdentical) {
  auto r1 = make_osmesa_renderer();
  auto r2 = make_osmesa_renderer();
  Scene s;
  s.meshes.push_back({.mesh = square(0.3f, 0), .color = {0.2f, 0.5f, 0.9f, 1}});
  s.meshes.push_back({.mesh = square(0.25f, 0.1f), .color = {1, 1, 1, 0.5f}, .pass = Pass::Transparent});
  s.labels.push_back({.anchor = {0, 0, 0}, .text = "A"});
  Camera cam = Camera::look_at({0.5, -1.5, 1}, {0, 0, 0}, {0, 0, 1}, Intrinsics::from_vertical_fov(50, 160, 120));
  Image a = r1->render(s, cam), b = r1->render(s, cam), c = r2->render(s, cam);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.pixels, c.pixels);
}

TEST(RenderBackend, TransparentMeshBlendsOverOpaque) {
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  Scene s;
  s.clear_color = {0, 0, 0, 1};
  s.meshes.push_back({.mesh = square(0.5f, 0), .color = {0, 0, 1, 1}, .lit = false});
  s.meshes.push_back({.mesh = square(0.2f, 0.1f), .color = {1, 0, 0, 0.5f}, .pass = Pass::Transparent, .lit = false});
  Image im = r->render(s, top_camera(64, 64));
  auto c = pixel(im, 32, 32);
  EXPECT_NEAR(c[0], 128, 2);
  EXPECT_EQ(c[1], 0);
  EXPECT_NEAR(c[2], 127, 2);
}

TEST(RenderBackend, TexturedQuadWithNearestFilteringShowsTexelsExactly) {
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  auto tex = std::make_shared<Image>(2, 2, 1);  // grey checker: top-left white
  tex->pixels = {255, 0, 0, 255};
  Scene s;
  s.clear_color = {0.5f, 0.5f, 0.5f, 1};
  const double h = 0.4;
  // Corners: texture top-left at world (-h, +h): seen from above, top-left of the image.
  s.quads.push_back({.corners = {Vec3(-h, h, 0), Vec3(h, h, 0), Vec3(h, -h, 0), Vec3(-h, -h, 0)}, .texture = tex});
  Image im = r->render(s, top_camera(80, 80));
  Vec2 tl, br;
  Camera cam = top_camera(80, 80);
  cam.project(Vec3(-h / 2, h / 2, 0), tl);
  cam.project(Vec3(h / 2, h / 2, 0), br);
  EXPECT_EQ(pixel(im, int(tl.x()), int(tl.y())), (std::array<int, 3>{255, 255, 255}));
  EXPECT_EQ(pixel(im, int(br.x()), int(br.y())), (std::array<int, 3>{0, 0, 0}));
}

TEST(RenderBackend, BackgroundImageIsCompositedUnderTheWorld) {
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  auto bg = std::make_shared<Image>(64, 64, 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      bg->at(x, y)[0] = static_cast<uint8_t>(x * 4);
      bg->at(x, y)[1] = static_cast<uint8_t>(y * 4);
    }
  Scene s;
  s.background = bg;
  s.meshes.push_back({.mesh = square(0.1f, 0), .color = {0, 0, 1, 1}, .lit = false});
  Image im = r->render(s, top_camera(64, 64));
  EXPECT_EQ(pixel(im, 5, 60), (std::array<int, 3>{20, 240, 0}));  // row 0 of the background is the top
  EXPECT_EQ(pixel(im, 32, 32), (std::array<int, 3>{0, 0, 255}));
}

TEST(RenderBackend, StereoViewDrawsEachEyeInItsHalf) {
  auto r = make_osmesa_renderer({.msaa_samples = 1});
  Scene s;
  s.clear_color = {0, 0, 0, 1};
  s.meshes.push_back({.mesh = square(0.1f, 0), .color = {1, 1, 0, 1}, .lit = false});
  Camera left = top_camera(40, 40), right = top_camera(40, 40);
  right.translation += Vec3(0.3, 0, 0);  // the square appears right of centre in the right eye
  Image im = r->render(s, View::side_by_side(left, right));
  ASSERT_EQ(im.width, 80);
  EXPECT_EQ(pixel(im, 20, 20)[0], 255);
  EXPECT_EQ(pixel(im, 40 + 20, 20)[0], 0);
  Vec2 p;
  right.project(Vec3(0, 0, 0), p);
  EXPECT_EQ(pixel(im, 40 + int(std::lround(p.x())), 20)[0], 255);
}

TEST(RenderBackend, NullBackendGivesTheClearedImageAndCounts) {
  auto r = make_null_renderer();
  Scene s;
  s.clear_color = {1, 0, 0, 1};
  s.meshes.push_back({.mesh = square(0.1f, 0), .color = {0, 0, 1, 1}});
  Image im = r->render(s, top_camera(32, 16));
  EXPECT_EQ(im.width, 32);
  EXPECT_EQ(pixel(im, 16, 8), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(r->last_stats().triangles, 2u);
  EXPECT_EQ(r->backend_name(), "null");
}

TEST(RenderBackend, BadViewsAreRenderErrors) {
  auto r = make_null_renderer();
  Scene s;
  EXPECT_THROW(r->render(s, View{}), RenderError);
  View v = View::single(top_camera(32, 32));
  v.width = 16;
  EXPECT_THROW(r->render(s, v), RenderError);
  Camera c = top_camera(8, 8);
  c.intrinsics.fx = 0;
  EXPECT_THROW(r->render(s, c), RenderError);
  auto g = make_osmesa_renderer();
  EXPECT_THROW(g->render(s, v), RenderError);
}

}  // namespace
}  // namespace c3d::sim::render
