// Calibration from a rig's world board of AprilTags (`c3d-ar calibrate
// --rig`): views of recordings/ar/calibration_board_rig.json painted through a
// distorted camera recover its intrinsics and its lens as the chessboard does;
// views that show only part of the board count; a board that is not flat, or
// too few views, are errors that say so.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "ar_tool_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/calibration.h"
#include "c3d/ar_runtime/webcam_effects.h"
#include "test_helpers.h"

namespace c3d::ar {
namespace {

const std::string kBoardRig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/calibration_board_rig.json";

/// The board seen from 8 places around it, then from close up with its
/// image pushed into each corner and along each edge of the image (where
/// the lens distorts most), tilted: 8 + 16 views.
std::vector<cv::Mat> board_views(const Rig& rig, const CameraModel& ideal) {
  const TagScene scene(rig);
  std::vector<std::pair<Vec3, Vec3>> eyes{
      {{0, -0.05, 0.45}, {0, 0, 0}},       {{0.2, -0.2, 0.35}, {0.02, 0, 0}},  {{-0.2, -0.15, 0.35}, {0, 0.02, 0}},
      {{0.05, 0.25, 0.35}, {0, 0, 0}},     {{-0.25, 0.1, 0.3}, {0, -0.02, 0}}, {{0.25, 0.05, 0.32}, {0, 0, 0}},
      {{0.0, -0.3, 0.3}, {0.03, 0.03, 0}}, {{0.1, 0.1, 0.4}, {-0.03, 0, 0}}};
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4;
    for (const double tilt : {0.06, -0.08}) {
      // Looking past the board's centre: it lands in a corner or at an edge of the image.
      const Vec3 off(0.085 * std::cos(a), 0.065 * std::sin(a), 0);
      eyes.push_back({Vec3(tilt * std::sin(a), tilt * std::cos(a), 0.24), -off});
    }
  }
  std::vector<cv::Mat> out;
  for (const auto& [eye, target] : eyes) {
    PaintOptions o;
    o.gray = true;
    out.push_back(paint_quads(ideal, camera_looking_at(eye, target, Vec3::UnitY()).inverse(), scene.quads({}), o));
  }
  return out;
}

std::vector<std::string> names_of(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back("view" + std::to_string(i));
  return names;
}

TagBoardSpec spec_of(const Rig& rig) {
  TagBoardSpec s;
  s.tags = rig.world;
  s.family = rig.family;
  return s;
}

TEST(ArTagBoardCalibration, RecoversTheIntrinsicsAndTheLensOfADistortedCamera) {
  const Rig rig = read_rig_file(kBoardRig);
  ASSERT_EQ(rig.world.size(), 20u);
  CameraModel truth = CameraModel::pinhole(640, 480, 600, 600, 318.0, 243.0);
  truth.distortion = {-0.25, 0.08, 0, 0, 0};
  const CameraModel ideal = WebcamSimulator::ideal_for(truth);
  WebcamSimulator lens(truth, ideal, {});  // the distortion alone
  std::vector<cv::Mat> views;
  for (std::size_t i = 0; const auto& v : board_views(rig, ideal)) views.push_back(lens.apply(v, i++));
  const CalibrationResult r = calibrate_tag_board(views, names_of(views.size()), spec_of(rig));
  EXPECT_EQ(r.used.size(), views.size());  // the close views too, which show part of the board
  EXPECT_NEAR(r.camera.fx, truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(r.camera.fy, truth.fy, 0.01 * truth.fy);
  EXPECT_NEAR(r.camera.cx, truth.cx, 3.0);
  EXPECT_NEAR(r.camera.cy, truth.cy, 3.0);
  EXPECT_NEAR(r.camera.distortion[0], truth.distortion[0], 0.03);
  ASSERT_TRUE(r.camera.avg_reprojection_error.has_value());
  EXPECT_LT(*r.camera.avg_reprojection_error, 0.3);
  // The model maps the image as the truth does: the ray of a pixel, out to
  // the image's corners (where the chessboard test's 8 views, which keep the
  // board nearer the middle, are 4-6 px off), within 2.5 px.
  double worst = 0;
  for (const cv::Point2f corner : {cv::Point2f(40.f, 30.f), cv::Point2f(600.f, 30.f), cv::Point2f(40.f, 450.f),
                                   cv::Point2f(600.f, 450.f), cv::Point2f(100.f, 90.f), cv::Point2f(540.f, 390.f)}) {
    std::vector<cv::Point2f> in{corner}, a, b;
    cv::undistortPoints(in, a, cv::Mat(truth.camera_matrix()), truth.distortion_mat());
    cv::undistortPoints(in, b, cv::Mat(r.camera.camera_matrix()), r.camera.distortion_mat());
    const double off_px = cv::norm(a[0] - b[0]) * truth.fx;
    EXPECT_LT(off_px, 2.5) << corner;
    worst = std::max(worst, off_px);
  }
  std::printf("tag board: %zu of %zu views, fx %.2f (truth 600), cx %.2f cy %.2f, k1 %.4f (truth -0.25), RMS %.3f px, "
              "rays off by %.2f px at most\n",
              r.used.size(), views.size(), r.camera.fx, r.camera.cx, r.camera.cy, r.camera.distortion[0],
              *r.camera.avg_reprojection_error, worst);
}

TEST(ArTagBoardCalibration, ABoardThatIsNotFlatOrTooFewViewsAreErrors) {
  const Rig rig = read_rig_file(kBoardRig);
  const CameraModel cam = test::test_camera();
  const auto views = board_views(rig, cam);
  TagBoardSpec bent = spec_of(rig);
  bent.tags[7].center.z() = 0.01;
  try {
    calibrate_tag_board(views, names_of(views.size()), bent);
    ADD_FAILURE() << "a bent board was accepted";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("not in one plane (tag 107 is 10.000000 mm off"), std::string::npos)
        << e.what();
  }
  const std::vector<cv::Mat> two(views.begin(), views.begin() + 2);
  std::vector<cv::Mat> blank(3, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  blank.insert(blank.end(), two.begin(), two.end());
  try {
    calibrate_tag_board(blank, names_of(blank.size()), spec_of(rig));
    ADD_FAILURE() << "two views were enough";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("4 or more of the board's 20 tags were seen in 2 of 5 images"),
              std::string::npos)
        << e.what();
  }
  TagBoardSpec twice = spec_of(rig);
  twice.tags[3].id = twice.tags[2].id;
  EXPECT_THROW(calibrate_tag_board(views, names_of(views.size()), twice), ArError);
}

TEST(ArTagBoardCalibration, TheCommandLineCalibratesFromTheRigsBoard) {
  ASSERT_TRUE(std::filesystem::exists(test::kArTool)) << "build the c3d-ar target";
  const Rig rig = read_rig_file(kBoardRig);
  const CameraModel truth = CameraModel::pinhole(640, 480, 560, 560, 322.5, 236.0);
  c3d::test::TempDir dir;
  const auto shots = dir.path() / "shots";
  std::filesystem::create_directories(shots);
  for (std::size_t i = 0; const auto& v : board_views(rig, truth))
    cv::imwrite((shots / ("shot" + std::to_string(10 + i++) + ".png")).string(), v);
  const std::string out = (dir.path() / "camera.yml").string();
  const auto r = test::run_tool(test::kArTool + " calibrate " + shots.string() + " --rig " + kBoardRig + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("avg_reprojection_error"), std::string::npos) << r.out;
  const CameraModel got = read_camera_file(out);
  EXPECT_NEAR(got.fx, truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(got.cx, truth.cx, 3.0);
  // A chessboard's options do not go with a rig.
  EXPECT_EQ(test::run_tool(test::kArTool + " calibrate " + shots.string() + " --rig " + kBoardRig +
                           " --board 7x5 -o " + out)
                .code,
            2);
}

}  // namespace
}  // namespace c3d::ar
