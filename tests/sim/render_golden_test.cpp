// Golden images of fixed scenes (recordings/scenes/*.jsonl) rendered by the
// OSMesa backend, compared with a small tolerance (antialiasing and font
// rasterization may differ in a few edge pixels between Mesa versions).
//
// Regenerate after an intended change of the look:
//   C3D_UPDATE_GOLDEN=1 build/bin/c3d_render_tests --gtest_filter='RenderGolden.*'
// (writes tests/sim/golden/*.png; check them by eye before committing).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "c3d/core/construction.h"
#include "c3d/core/scene_reader.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render {
namespace {

namespace fs = std::filesystem;

void load_scene(Construction& c, const std::string& name) {
  std::ifstream in(std::string(C3D_SOURCE_DIR) + "/recordings/scenes/" + name + ".jsonl");
  ASSERT_TRUE(in) << name;
  read_scene(in, [&](std::size_t, const nlohmann::json& cmd) { c.apply(cmd); });
}

Image render_scene(const std::string& name, const DisplayState& display, int w = 320, int h = 240) {
  Construction c;
  load_scene(c, name);
  ConstructionSceneBuilder builder;
  DisplayState d = display;
  d.options = display_options_for(construction_bounds(c), display.options);
  Scene scene = builder.build(c, d);
  Camera cam = frame_construction(c, Intrinsics::from_vertical_fov(45, w, h));
  return make_osmesa_renderer()->render(scene, cam);
}

void expect_matches_golden(const Image& image, const std::string& golden_name) {
  const fs::path path = fs::path(C3D_SOURCE_DIR) / "tests/sim/golden" / (golden_name + ".png");
  if (std::getenv("C3D_UPDATE_GOLDEN")) {
    fs::create_directories(path.parent_path());
    write_png(image, path.string());
    GTEST_SKIP() << "wrote " << path;
  }
  ASSERT_TRUE(fs::exists(path)) << path << " is missing: regenerate with C3D_UPDATE_GOLDEN=1";
  const Image golden = read_png(path.string());
  const ImageDifference d = compare_images(image, golden, 24);
  // At most 0.5% of the pixels may differ by more than 24 levels.
  EXPECT_LE(d.fraction_over_threshold, 0.005) << golden_name << ": max difference " << d.max_difference;
  if (d.fraction_over_threshold > 0.005) {
    const fs::path out = fs::path(C3D_BINARY_DIR) / ("golden_actual_" + golden_name + ".png");
    write_png(image, out.string());
    ADD_FAILURE() << "actual image written to " << out;
  }
}

TEST(RenderGolden, HelixWithFrenetFrameCurvatureCircleAndOsculatingSphere) {
  expect_matches_golden(render_scene("helix_frenet", {}), "helix_frenet");
}

TEST(RenderGolden, TwoCylindersWithTheirIntersectionCurve) {
  expect_matches_golden(render_scene("two_cylinders", {}), "two_cylinders");
}

TEST(RenderGolden, SweepsWithOneHighlightedAndOneSelected) {
  DisplayState d;
  d.highlight = {"helicoid"};
  d.selection = {"meridian"};
  expect_matches_golden(render_scene("sweeps", d), "sweeps_highlight");
}

TEST(RenderGolden, SaddleInFalseColourGaussianCurvature) {
  DisplayState d;
  d.options.surface_coloring = SurfaceColoring::Gaussian;
  expect_matches_golden(render_scene("saddle_curvatures", d), "saddle_gaussian");
}

TEST(RenderGolden, ElementaryObjectsWithCurvatureCombOff) {
  expect_matches_golden(render_scene("elementary", {}), "elementary");
}

}  // namespace
}  // namespace c3d::sim::render
