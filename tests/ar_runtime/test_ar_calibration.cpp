// Calibration on rendered chessboard images recovers the camera that
// rendered them (intrinsics and radial distortion); camera files round-trip
// and malformed ones are refused with the file and the entry named.
#include <filesystem>
#include <fstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/calibration.h"
#include "c3d/ar_runtime/webcam_effects.h"

namespace c3d::ar {
namespace {


std::vector<std::string> names_of(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back("view" + std::to_string(i));
  return names;
}

TEST(ArCalibration, RecoversTheIntrinsicsOfAnIdealCamera) {
  const CameraModel truth = CameraModel::pinhole(640, 480, 560, 560, 322.5, 236.0);
  const ChessboardSpec spec;
  const auto views = test::chessboard_views(truth, spec);
  const CalibrationResult r = calibrate_chessboard(views, names_of(views.size()), spec);
  EXPECT_EQ(r.used.size(), views.size());
  EXPECT_NEAR(r.camera.fx, truth.fx, 0.005 * truth.fx);
  EXPECT_NEAR(r.camera.fy, truth.fy, 0.005 * truth.fy);
  EXPECT_NEAR(r.camera.cx, truth.cx, 2.0);
  EXPECT_NEAR(r.camera.cy, truth.cy, 2.0);
  EXPECT_NEAR(r.camera.distortion[0], 0.0, 0.02);
  ASSERT_TRUE(r.camera.avg_reprojection_error.has_value());
  EXPECT_LT(*r.camera.avg_reprojection_error, 0.2);
}

TEST(ArCalibration, RecoversRadialDistortion) {
  CameraModel truth = CameraModel::pinhole(640, 480, 600, 600, 318.0, 243.0);
  truth.distortion = {-0.25, 0.08, 0, 0, 0};
  const ChessboardSpec spec;
  CameraModel ideal = truth;
  ideal.distortion = {};
  std::vector<cv::Mat> views;
  WebcamSimulator lens(truth, ideal, {});  // the distortion alone
  for (std::size_t i = 0; const auto& v : test::chessboard_views(ideal, spec)) views.push_back(lens.apply(v, i++));
  const CalibrationResult r = calibrate_chessboard(views, names_of(views.size()), spec);
  EXPECT_NEAR(r.camera.fx, truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(r.camera.cx, truth.cx, 3.0);
  EXPECT_NEAR(r.camera.distortion[0], truth.distortion[0], 0.03);
  // What matters: the model maps the image like the truth does (near the corner of the image).
  std::vector<cv::Point2f> corner{{100.f, 90.f}}, a, b;
  cv::undistortPoints(corner, a, cv::Mat(truth.camera_matrix()), truth.distortion_mat());
  cv::undistortPoints(corner, b, cv::Mat(r.camera.camera_matrix()), r.camera.distortion_mat());
  EXPECT_LT(cv::norm(a[0] - b[0]) * truth.fx, 1.5);
}

TEST(ArCalibration, TooFewBoardsIsAnErrorNamingTheCount) {
  const ChessboardSpec spec;
  std::vector<cv::Mat> blank(4, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  try {
    calibrate_chessboard(blank, names_of(4), spec);
    FAIL() << "no error";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("found in 0 of 4"), std::string::npos) << e.what();
  }
}

TEST(ArCalibration, CameraFileRoundTripsAndBadFilesNameTheEntry) {
  const auto dir = std::filesystem::temp_directory_path() / ("c3d_ar_cam_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  CameraModel c = CameraModel::pinhole(1280, 720, 900.5, 901.25, 640.5, 359.75);
  c.distortion = {-0.1, 0.02, 0.001, -0.002, 0.003};
  c.avg_reprojection_error = 0.21;
  const std::string path = (dir / "camera.yml").string();
  write_camera_file(path, c);
  const CameraModel r = read_camera_file(path);
  EXPECT_EQ(r.width, 1280);
  EXPECT_EQ(r.height, 720);
  EXPECT_EQ(r.fx, c.fx);
  EXPECT_EQ(r.cy, c.cy);
  EXPECT_EQ(r.distortion, c.distortion);
  EXPECT_EQ(r.avg_reprojection_error, c.avg_reprojection_error);
  {
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* key : {"image_width", "image_height", "camera_matrix", "distortion_coefficients",
                            "avg_reprojection_error", "opencv-matrix"})
      EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const std::string bad = (dir / "bad.yml").string();
  std::ofstream(bad) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  try {
    read_camera_file(bad);
    FAIL() << "no error";
  } catch (const ArError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_matrix"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_camera_file((dir / "missing.yml").string()), ArError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace c3d::ar
