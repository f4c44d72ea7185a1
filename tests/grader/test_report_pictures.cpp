// The report's pictures show what is graded: for every bundled exercise and
// every kind of session, each task's picture whose object exists holds enough
// pixels of the highlight colour (the object, drawn through the translucent
// surfaces and framed with its inputs); the two-cylinder exercise's picture of
// the circle of curvature shows the circle as a ring, not a dot.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "c3d/grader/batch.h"
#include "c3d/grader/html_report.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/image.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 240;
constexpr int kMinimumPixels = 20;  // the smallest object, a point framed with its inputs, covers about 35

/// The pixels within 40 of the highlight colour (#ff00ff) in each channel, and their box.
struct Highlight {
  int pixels = 0;
  int min_x = kWidth, max_x = -1, min_y = kHeight, max_y = -1;
};

Highlight highlight_in(const fs::path& png) {
  const auto img = sim::render::read_png(png.string());
  Highlight h;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      if (p[0] >= 215 && p[1] <= 40 && p[2] >= 215) {
        ++h.pixels;
        h.min_x = std::min(h.min_x, x);
        h.max_x = std::max(h.max_x, x);
        h.min_y = std::min(h.min_y, y);
        h.max_y = std::max(h.max_y, y);
      }
    }
  return h;
}

/// Whether the renderer draws the object at all (a highlight overlay is made
/// for it); a number is drawn through its inputs.
bool drawable(const Construction& c, const std::string& id) {
  const auto o = c.find(id);
  if (!o) return false;
  if (o->evaluation.kind == Kind::Scalar) return true;
  sim::render::ConstructionSceneBuilder builder;
  sim::render::DisplayState display;
  display.highlight = {id};
  const sim::render::Scene scene = builder.build(c, display);
  for (const auto& m : scene.meshes)
    if (m.pass == sim::render::Pass::Overlay) return true;
  for (const auto& l : scene.lines)
    if (l.pass == sim::render::Pass::Overlay) return true;
  return false;
}

TEST(ReportPictures, EveryTaskPictureOfEveryBundledExerciseShowsItsObject) {
  test::TempDir dir("ReportPictures");
  ReportOptions options;
  options.picture_width = kWidth;
  options.picture_height = kHeight;
  int pictures = 0, undrawable = 0;
  for (const fs::path& ex : test::bundled_exercises()) {
    const PreparedExercise prep = prepare_exercise(load_exercise((ex / "exercise.json").string()));
    std::vector<std::shared_ptr<Construction>> finals;
    const auto results = grade_batch(prep, collect_sessions({(ex / "sessions").string()}), {}, &finals);
    const fs::path report = dir.path() / ex.filename();
    write_html_report(report.string(), prep, results, finals, options);
    for (std::size_t i = 0; i < results.size(); ++i)
      for (std::size_t k = 0; k < results[i].tasks.size(); ++k) {
        if (results[i].tasks[k].object_id.empty()) continue;
        if (!drawable(*finals[i], results[i].tasks[k].object_id)) {
          // Not a matter of the picture: the renderer makes no mesh of it.
          std::cout << "not drawn by the renderer: " << ex.filename() << " " << results[i].student << " "
                    << results[i].tasks[k].name << " (" << results[i].tasks[k].object_id << ")\n";
          ++undrawable;
          continue;
        }
        const fs::path png = report / (page_name(results[i].student, i) + "-task" + std::to_string(k + 1) + ".png");
        ASSERT_TRUE(fs::exists(png)) << png;
        const Highlight h = highlight_in(png);
        EXPECT_GE(h.pixels, kMinimumPixels) << png << ": " << results[i].tasks[k].name << " ("
                                            << results[i].tasks[k].object_id << ")";
        ++pictures;
      }
  }
  EXPECT_GE(pictures, 40);
  EXPECT_LE(undrawable, pictures / 20);
}

TEST(ReportPictures, TheCircleOfCurvatureOfTwoCylindersIsSeenAsARing) {
  test::TempDir dir("ReportPicturesCircle");
  const fs::path ex = test::exercises_dir() / "two-cylinders";
  const PreparedExercise prep = prepare_exercise(load_exercise((ex / "exercise.json").string()));
  std::vector<std::shared_ptr<Construction>> finals;
  const auto results = grade_batch(prep, {(ex / "sessions" / "correct.jsonl").string()}, {}, &finals);
  ASSERT_EQ(results.size(), 1u);
  ReportOptions options;
  options.picture_width = kWidth;
  options.picture_height = kHeight;
  write_html_report((dir.path() / "report").string(), prep, results, finals, options);
  std::size_t circle_task = results[0].tasks.size();
  for (std::size_t k = 0; k < results[0].tasks.size(); ++k)
    if (results[0].tasks[k].name.find("circle of curvature") != std::string::npos) circle_task = k;
  ASSERT_LT(circle_task, results[0].tasks.size());
  ASSERT_EQ(results[0].tasks[circle_task].status, TaskStatus::Correct);
  const Highlight h = highlight_in(dir.path() / "report" /
                                   (page_name(results[0].student, 0) + "-task" + std::to_string(circle_task + 1) + ".png"));
  // A ring across a good part of the picture, drawn all round: far more pixels
  // than its box's side.
  EXPECT_GE(h.max_x - h.min_x, kWidth / 5);
  EXPECT_GE(h.max_y - h.min_y, kHeight / 8);
  EXPECT_GE(h.pixels, 2 * (h.max_x - h.min_x));
}

}  // namespace
}  // namespace c3d::grader
