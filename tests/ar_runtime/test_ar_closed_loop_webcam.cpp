// The closed loop through a simulated webcam: the table camera of
// test_ar_closed_loop.cpp, but a 720p webcam with barrel distortion, blur,
// sensor noise and MJPG-like JPEG compression (webcam_effects.h), calibrated
// from chessboard shots through the same webcam (calibrate_chessboard, as
// `c3d-ar calibrate` does) and tracked with that calibration. What a class's
// USB webcam gives, as near as can be without one.
#include <cstdio>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/calibration.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/ar_runtime/webcam_effects.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::ar {
namespace {

/// A webcam like those a class has (720p at 30 fps over MJPG, about 70
/// degrees across): principal point off centre, barrel distortion of a cheap lens.
CameraModel webcam() {
  CameraModel c = CameraModel::pinhole(1280, 720, 915, 913, 643.1, 357.2);
  c.distortion = {-0.10, 0.07, 0.0008, -0.0006, 0.0};
  return c;
}

WebcamEffects webcam_effects() {
  WebcamEffects e;
  e.blur_sigma_px = 0.7;
  e.noise_sigma = 2.0;
  e.jpeg_quality = 85;
  return e;
}

TEST(ArWebcamEffects, DistortionMovesAPointWhereTheCameraModelProjectsIt) {
  // A bright dot rendered where the ideal camera sees a 3D point appears,
  // after the simulation, where the real camera's model (distortion
  // included) projects that point.
  const CameraModel real = webcam();
  const CameraModel ideal = WebcamSimulator::ideal_for(real);
  EXPECT_LT(ideal.fx, real.fx);  // wider, to fill the distorted corners
  WebcamSimulator sim(real, ideal, {});
  for (const cv::Point3d p : {cv::Point3d(0.25, 0.18, 1.0), cv::Point3d(-0.3, 0.1, 1.0), cv::Point3d(0.0, -0.35, 1.0)}) {
    cv::Mat image(ideal.height, ideal.width, CV_8UC1, cv::Scalar(0));
    const cv::Point2d at(ideal.cx + ideal.fx * p.x / p.z, ideal.cy + ideal.fy * p.y / p.z);
    cv::circle(image, cv::Point(cvRound(at.x * 16), cvRound(at.y * 16)), 3 * 16, cv::Scalar(255), cv::FILLED,
               cv::LINE_AA, 4);
    const cv::Mat out = sim.apply(image, 0);
    const cv::Moments m = cv::moments(out);
    const cv::Point2d seen(m.m10 / m.m00, m.m01 / m.m00);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(std::vector<cv::Point3d>{p}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                      cv::Mat(real.camera_matrix()), real.distortion_mat(), projected);
    EXPECT_LT(cv::norm(seen - projected[0]), 0.15) << p;
  }
}

TEST(ArWebcamEffects, NoiseAndCompressionAreTheSameBytesForTheSameFrame) {
  const CameraModel real = webcam();
  const CameraModel ideal = WebcamSimulator::ideal_for(real);
  WebcamSimulator a(real, ideal, webcam_effects()), b(real, ideal, webcam_effects());
  cv::Mat image(ideal.height, ideal.width, CV_8UC3, cv::Scalar(90, 80, 70));
  cv::rectangle(image, cv::Rect(200, 150, 120, 90), cv::Scalar(230, 230, 230), cv::FILLED);
  const cv::Mat f0 = a.apply(image, 0), f0_again = b.apply(image, 0), f1 = a.apply(image, 1);
  EXPECT_EQ(cv::norm(f0, f0_again, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(f0, f1, cv::NORM_INF), 0.0);  // another frame, other noise
  // Noise of sigma 2 on a flat region: the standard deviation is about 2
  // (JPEG smooths a little of it away).
  cv::Scalar mean, dev;
  cv::meanStdDev(f0(cv::Rect(20, 20, 100, 80)), mean, dev);
  EXPECT_GT(dev[0], 0.8);
  EXPECT_LT(dev[0], 2.5);
}

/// A teacher's calibration shots, as docs/ar.md asks: the board (30 x 22.5
/// cm) at 0.45-0.6 m, tilted, and seen in every part of the image, its
/// corners included (a board only in the middle leaves k2 to guesswork
/// where the table scene is).
std::vector<cv::Mat> calibration_shots(const CameraModel& ideal, const ChessboardSpec& spec) {
  const cv::Mat tex = chessboard_texture(spec, 20);
  const double w = spec.square * (spec.inner_corners.width + 3), h = spec.square * (spec.inner_corners.height + 3);
  const TexturedQuad board{tex, {Vec3(-w / 2, h / 2, 0), Vec3(w / 2, h / 2, 0), Vec3(w / 2, -h / 2, 0),
                                 Vec3(-w / 2, -h / 2, 0)}};
  std::vector<cv::Mat> out;
  for (int i = 0; i < 18; ++i) {
    const double ax = (i % 3 - 1) * 17.0, ay = ((i / 3) % 3 - 1) * 11.0;  // where the board appears (degrees)
    const double tilt = (i < 9 ? 20.0 : -25.0) * M_PI / 180, distance = i < 9 ? 0.5 : 0.58;
    const Vec3 eye(distance * std::sin(tilt), -0.1 * std::sin(tilt), distance * std::cos(tilt));
    Eigen::Isometry3d camera = camera_looking_at(eye, Vec3::Zero(), Vec3::UnitY());
    camera.linear() = camera.linear() * Eigen::AngleAxisd(ay * M_PI / 180, Vec3::UnitX()).toRotationMatrix() *
                      Eigen::AngleAxisd(-ax * M_PI / 180, Vec3::UnitY()).toRotationMatrix();
    PaintOptions o;
    o.background = cv::Scalar(128, 128, 128);
    out.push_back(paint_quads(ideal, camera.inverse(), {board}, o));
  }
  return out;
}

TEST(ArClosedLoopWebcam, ADistortedNoisyCompressedWebcamStillGivesThePosesAndTheConstruction) {
  sim::synth::SynthOptions so;
  so.rate = 60;
  const auto [synth, truth] = test::synthesize_desk_session(so, "closed_loop_webcam");

  const Rig rig = read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json");
  const CameraModel real = webcam();
  const CameraModel ideal = WebcamSimulator::ideal_for(real);
  SyntheticCameraOptions co;
  co.world_from_camera = camera_looking_at({-0.04, -0.66, 0.5}, {-0.15, -0.21, 0.06});  // test_ar_closed_loop's
  SyntheticCamera camera(rig, ideal, co);
  WebcamSimulator lens(real, ideal, webcam_effects());

  // The teacher's calibration: a chessboard filmed by the same webcam.
  const ChessboardSpec spec;
  std::vector<cv::Mat> shots;
  std::vector<std::string> names;
  for (const auto& v : calibration_shots(ideal, spec)) {
    names.push_back("shot" + std::to_string(shots.size()));
    shots.push_back(lens.apply(v, 1000 + static_cast<int64_t>(shots.size())));
  }
  const CalibrationResult calibration = calibrate_chessboard(shots, names, spec);
  ASSERT_EQ(calibration.used.size(), shots.size());
  const CameraModel calibrated = calibration.camera;
  EXPECT_NEAR(calibrated.fx, real.fx, 0.005 * real.fx);
  EXPECT_NEAR(calibrated.distortion[0], real.distortion[0], 0.01);
  EXPECT_LT(*calibrated.avg_reprojection_error, 0.3);
  std::printf("webcam calibration: fx %.1f (true %.1f), cx %.1f (%.1f), k1 %.3f (%.3f), RMS %.2f px\n",
              calibrated.fx, real.fx, calibrated.cx, real.cx, calibrated.distortion[0], real.distortion[0],
              *calibrated.avg_reprojection_error);

  TrackerOptions to;
  to.static_camera = true;
  RigTracker tracker(rig, calibrated, to);
  Construction construction;
  std::vector<journal::Record> journaled;
  ArSession ar(tracker, construction, [&](const journal::Record& r) { journaled.push_back(r); });
  const double fps = 15;  // every other frame of a 30 fps webcam: the test's time
  const int frames = static_cast<int>(truth.end_time() * fps);
  std::vector<double> raw_mm, raw_deg;
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    const auto image = camera.frame_at(truth, t);
    ASSERT_TRUE(image.has_value());
    const auto out = ar.process_frame(Frame{lens.apply(*image, i), t, i});
    for (const auto& d : out.tracked.devices) {
      const auto expected = truth.pose_at(d.device, t);
      if (!expected) continue;
      raw_mm.push_back(1000 * (d.raw_world_from_device.translation() - expected->translation()).norm());
      raw_deg.push_back(test::angle_deg(d.raw_world_from_device.linear(), expected->linear()));
    }
  }
  std::printf("webcam closed loop: %d frames, %zu device poses: raw p95 %.2f mm %.2f deg, max %.2f mm %.2f deg\n",
              frames, raw_mm.size(), test::p95(raw_mm), test::p95(raw_deg), test::max_of(raw_mm),
              test::max_of(raw_deg));
  EXPECT_GT(raw_mm.size(), static_cast<std::size_t>(1.6 * frames));
  EXPECT_LT(test::p95(raw_mm), 2.0);
  EXPECT_LT(test::p95(raw_deg), 1.0);
  // Every frame too (worst 1.44 mm, 0.68 deg; with the true camera model
  // instead of the calibration 1.94 mm; a calibration with the board only in
  // the middle of the image gave 5.8 mm, 3.5 deg).
  EXPECT_LT(test::max_of(raw_mm), 2.0);
  EXPECT_LT(test::max_of(raw_deg), 1.0);
  ASSERT_EQ(ar.layer().command_count(), static_cast<int64_t>(synth.commands));
  test::expect_same_construction(construction, synth.command_records, 0.002);
  test::expect_replay_verifies(rig, calibrated, journaled, construction, "c3d_ar_closed_loop_webcam");
}

}  // namespace
}  // namespace c3d::ar
