// The closed loop through a simulated webcam: the table camera of
// test_ar_closed_loop.cpp, but a 720p webcam with barrel distortion, blur,
// sensor noise and MJPG-like JPEG compression (webcam_effects.h), tracked
// with its calibration. What a class's USB webcam gives, as near as can be
// without one.
#include <cstdio>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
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

const char* kScript = R"({"op": "point", "id": "A", "at": [-0.06, 0.02, 0.08]}
{"op": "point", "id": "B", "at": [0.06, 0.0, 0.1]}
{"op": "point", "id": "C", "at": [0.0, 0.08, 0.06]}
{"op": "line", "id": "AB", "through": ["A", "B"]}
)";

TEST(ArClosedLoopWebcam, ADistortedNoisyCompressedWebcamStillGivesThePosesAndTheConstruction) {
  std::istringstream script_text(kScript);
  const auto script = sim::synth::parse_script(script_text, "closed_loop_webcam");
  sim::synth::SynthOptions so;
  so.rate = 60;
  test::MemoryWriter session;
  const auto synth = sim::synth::synthesize(script, so, session);
  const DeviceTrajectory truth(test::samples_of(session.records));

  const Rig rig = read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json");
  const CameraModel real = webcam();
  const CameraModel ideal = WebcamSimulator::ideal_for(real);
  SyntheticCameraOptions co;
  co.world_from_camera = test::look_at({-0.04, -0.66, 0.5}, {-0.15, -0.21, 0.06});  // test_ar_closed_loop's
  SyntheticCamera camera(rig, ideal, co);
  WebcamSimulator lens(real, ideal, webcam_effects());

  TrackerOptions to;
  to.static_camera = true;
  RigTracker tracker(rig, real, to);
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
  // The worst frame is 1.94 mm, 0.71 deg (the ideal camera's 1.33 mm): the
  // bound leaves room for another machine's JPEG library.
  EXPECT_LT(test::max_of(raw_mm), 2.5);
  EXPECT_LT(test::max_of(raw_deg), 1.0);
  ASSERT_EQ(ar.layer().command_count(), static_cast<int64_t>(synth.commands));
  test::expect_same_construction(construction, synth.command_records, 0.002);
  test::expect_replay_verifies(rig, real, journaled, construction, "c3d_ar_closed_loop_webcam");
}

}  // namespace
}  // namespace c3d::ar
