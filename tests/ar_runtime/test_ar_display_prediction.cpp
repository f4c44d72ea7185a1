// The overlay of a frame shown after a latency (display_prediction.h): the
// pen and the camera drawn where the motion model puts them when the frame is
// shown, the journal keeping the filtered poses at the frame's time.
#include <opencv2/imgproc.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/display_prediction.h"
#include "c3d/ar_runtime/overlay.h"
#include "c3d/ar_runtime/tag_scene.h"

namespace c3d::ar {
namespace {

using test::pose;

/// The example rig filmed by a camera that drifts sideways at 2 cm/s while
/// the pen moves at 10 cm/s, both at constant velocity, from frame 0.
struct ConstantVelocityScene {
  Rig rig = test::example_rig();
  CameraModel camera = test::test_camera(1280, 720);
  TagScene scene{rig};
  const Vec3 pen_velocity{0.10, 0.0, 0.0};
  const Vec3 camera_velocity{0.02, 0.0, 0.0};
  Eigen::Isometry3d world_from_camera(double t) const {
    return camera_looking_at(Vec3(0.0, -0.35, 0.45) + t * camera_velocity, {0.0, 0.0, 0.0});
  }
  Eigen::Isometry3d world_from_pen(double t) const { return pose(Vec3(-0.06, 0.0, 0.08) + t * pen_velocity, 0); }
  Eigen::Isometry3d world_from_pip() const { return pose({0.0, -0.12, 0.03}, 0); }
  cv::Mat frame(double t) const {
    return test::paint_rig(scene, camera, world_from_camera(t), {{"pen0", world_from_pen(t)}, {"pip0", world_from_pip()}});
  }
};

TEST(ArDisplayPrediction, AMovingPenIsDrawnWherePredictedWhileTheJournalKeepsTheFrameTime) {
  const ConstantVelocityScene s;
  const double fps = 30, latency = 0.05;
  TrackerOptions options;
  options.display_latency_s = latency;
  RigTracker tracker(s.rig, s.camera, options);
  Construction construction;
  std::vector<journal::Record> journaled;
  ArSession session(tracker, construction, [&](const journal::Record& r) { journaled.push_back(r); });
  FrameOutcome out;
  cv::Mat image;
  const int frames = 30;
  double t = 0;
  for (int i = 0; i < frames; ++i) {
    t = i / fps;
    image = s.frame(t);
    out = session.process_frame(Frame{image, t, i});
  }
  ASSERT_EQ(out.tracked.devices.size(), 2u);
  const DisplayPoses shown = predict_display_poses(tracker, out.tracked, latency);
  ASSERT_TRUE(shown.world_from_camera.has_value());
  ASSERT_EQ(shown.devices.count("pen0"), 1u);

  // The closed form of the constant-velocity prediction: the pen 5 mm
  // further along its path. The filter has learnt its velocity from a
  // second of painted frames (the raw poses about 0.5 mm off).
  const Vec3 pen_then = s.world_from_pen(t + latency).translation();
  const Vec3 pen_now = s.world_from_pen(t).translation();
  EXPECT_LT((shown.devices.at("pen0").translation() - pen_then).norm(), 1.5e-3);
  EXPECT_GT((shown.devices.at("pen0").translation() - pen_now).norm(), 3.5e-3);
  // The camera's own pose (1-2 mm off here: a small board from 0.57 m) is
  // carried forward by its filter alike.
  const auto camera_then = tracker.predict(s.rig.camera_device, t + latency);
  ASSERT_TRUE(camera_then.has_value());
  EXPECT_EQ(shown.world_from_camera->matrix(), camera_then->matrix());
  EXPECT_NE(shown.world_from_camera->matrix(), out.tracked.world_from_camera->matrix());
  // The prediction is the filter's estimate carried forward, whatever its velocity.
  const auto carried = tracker.predict("pen0", t + latency);
  ASSERT_TRUE(carried.has_value());
  EXPECT_EQ(shown.devices.at("pen0").matrix(), carried->matrix());

  // The journal keeps the filtered pose at the frame's time: the last pen
  // sample is the frame's filtered pose, within 1.5 mm of the truth then.
  std::optional<journal::Sample> pen_sample;
  for (const auto& s : test::samples_of(journaled))
    if (s.device == "pen0") pen_sample = s;
  ASSERT_TRUE(pen_sample.has_value());
  EXPECT_EQ(pen_sample->t, t);
  for (const auto& d : out.tracked.devices)
    if (d.device == "pen0") EXPECT_LT((pen_sample->pos - d.world_from_device.translation()).norm(), 1e-12);
  EXPECT_LT((pen_sample->pos - pen_now).norm(), 1.5e-3);

  // No latency: the frame's own poses.
  const DisplayPoses at_frame = predict_display_poses(tracker, out.tracked, 0.0);
  EXPECT_EQ(at_frame.world_from_camera->matrix(), out.tracked.world_from_camera->matrix());
  EXPECT_THROW(predict_display_poses(tracker, out.tracked, -0.01), ArError);

  // The pixels: the overlay drawn with the predicted poses is the overlay of
  // a layer whose pen and PIP samples are the predicted poses, drawn from the
  // predicted camera; and it differs from the frame-time overlay where the pen is.
  Overlay overlay(s.camera);
  const cv::Mat predicted = overlay.compose(image, shown, construction, session.layer());
  const cv::Mat at_frame_time = overlay.compose(image, out.tracked.world_from_camera, construction, session.layer());
  Construction reference_construction;
  interaction::InteractionLayer reference(reference_construction);
  reference.feed(camera_sample(s.rig.camera_device, *shown.world_from_camera, t));
  reference.feed(device_sample("pip0", shown.devices.at("pip0"), t));
  reference.feed(device_sample("pen0", shown.devices.at("pen0"), t));
  const cv::Mat expected = overlay.compose(image, shown.world_from_camera, reference_construction, reference);
  ASSERT_EQ(predicted.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(predicted, expected, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(diff > 2), 0);
  cv::absdiff(predicted, at_frame_time, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(diff > 30), 50);
}

TEST(ArDisplayPrediction, WithoutTheMotionModelTheFramePosesAreDrawn) {
  const ConstantVelocityScene s;
  TrackerOptions options;
  options.filter_model = FilterModel::OneEuro;
  RigTracker tracker(s.rig, s.camera, options);
  TrackedFrame last;
  for (int i = 0; i < 5; ++i) last = tracker.process(s.frame(i / 30.0), i, i / 30.0);
  const DisplayPoses shown = predict_display_poses(tracker, last, 0.05);
  for (const auto& d : last.devices) EXPECT_EQ(shown.devices.at(d.device).matrix(), d.world_from_device.matrix());
  EXPECT_EQ(shown.world_from_camera->matrix(), last.world_from_camera->matrix());
}

}  // namespace
}  // namespace c3d::ar
