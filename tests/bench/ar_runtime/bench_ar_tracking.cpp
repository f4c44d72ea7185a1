// AR runtime benchmarks: detection + pose + filter per frame (the tracker)
// beside raw apriltag_detector_detect on the same frames, at 640x480 and
// 1280x720; and the end-to-end frame (tracking, interaction layer, overlay
// through OSMesa) at 640x480, with and without multisampling. Frames are painted by homography: the example
// rig's world board, pen and PIP seen from half a metre.
#include <benchmark/benchmark.h>

#include <apriltag/apriltag.h>

#include <chrono>
#include <map>

#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/overlay.h"
#include "c3d/ar_runtime/rig_pose.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/ar_runtime/tag_scene.h"

namespace c3d::ar {
namespace {

Rig bench_rig() {
  return parse_rig(nlohmann::ordered_json::parse(R"({
    "world": {"tags": [
      {"id": 0, "size": 0.08, "center": [-0.06, 0.06, 0.0]}, {"id": 1, "size": 0.08, "center": [0.06, 0.06, 0.0]},
      {"id": 2, "size": 0.08, "center": [-0.06, -0.06, 0.0]}, {"id": 3, "size": 0.08, "center": [0.06, -0.06, 0.0]}]},
    "devices": {
      "pen0": {"tags": [{"id": 10, "size": 0.04, "center": [-0.07, 0.0, 0.005]}]},
      "pip0": {"tags": [{"id": 30, "size": 0.05, "center": [-0.05, 0.0, 0.0]}, {"id": 31, "size": 0.05, "center": [0.05, 0.0, 0.0]}]}}
  })"));
}

// A moving view: the camera sways on a 3 cm circle, the pen on a 10 cm one
// and the PIP turns, each closing after kFrames frames (6 mm, 2 cm and 1.4
// degrees a frame), so that the tracker works from one frame to the next as in
// a session; frame 0 is the view the single-frame benchmarks use.
constexpr int kFrames = 32;

struct Scene {
  Rig rig = bench_rig();
  CameraModel cam;
  std::vector<cv::Mat> frames;
  const cv::Mat& frame() const { return frames.front(); }
  explicit Scene(int w, int h, int count = 1) : cam(CameraModel::from_fov(w, h, 60)) {
    TagScene scene(rig);
    PaintOptions po;
    po.gray = true;
    for (int i = 0; i < count; ++i) {
      const double a = 2 * M_PI * i / kFrames;
      Eigen::Isometry3d pen = Eigen::Isometry3d::Identity(), pip = Eigen::Isometry3d::Identity();
      pen.translation() = Vec3(-0.12 + 0.05 * (1 - std::cos(a)), 0.05 + 0.05 * std::sin(a), 0.06);
      pip.translation() = Vec3(0.1, -0.14, 0.03);
      pip.linear() = Eigen::AngleAxisd(0.12 * std::sin(a), Vec3::UnitX()).toRotationMatrix();
      const Vec3 eye(0.03 * std::sin(a), -0.38 + 0.03 * (1 - std::cos(a)), 0.33);
      frames.push_back(paint_quads(cam, camera_looking_at(eye, {0.0, -0.03, 0}).inverse(),
                                   scene.quads({{"pen0", pen}, {"pip0", pip}}), po));
    }
  }
};

void BM_RawApriltagDetect(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kFrames);
  TagDetector detector;  // the same detector settings (1 thread, decimate 2)
  std::vector<image_u8_t> images;
  for (const auto& f : s.frames) images.push_back({f.cols, f.rows, static_cast<int32_t>(f.step[0]), f.data});
  std::size_t i = 0;
  for (auto _ : state) {
    zarray_t* d = apriltag_detector_detect(detector.raw(), &images[i++ % images.size()]);
    benchmark::DoNotOptimize(zarray_size(d));
    apriltag_detections_destroy(d);
  }
}

// The same frames as BM_RawApriltagDetect, in order.
void BM_TrackerFrame(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kFrames);
  RigTracker tracker(s.rig, s.cam);
  int64_t i = 0;
  std::size_t devices = 0;
  for (auto _ : state) {
    const auto f = tracker.process(s.frames[static_cast<std::size_t>(i) % s.frames.size()], i, static_cast<double>(i) / 30.0);
    devices = f.devices.size();
    ++i;
  }
  state.counters["devices"] = static_cast<double>(devices);
}

// The goal's ratio measured in pairs: every iteration runs raw detection and
// the tracker on the same frame, in alternating order, and times each, so that
// the host's slow drifts (other machines' load) fall on both alike. The
// counter "ratio" is tracker time over raw time. Third argument: the pose
// starts from the previous frame's (1, the default) or from IPPE candidates
// every frame (0).
void BM_TrackerOverRawPaired(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kFrames);
  TagDetector raw;
  TrackerOptions options;
  options.pose.use_prior = state.range(2) != 0;
  RigTracker tracker(s.rig, s.cam, options);
  using Clock = std::chrono::steady_clock;
  Clock::duration raw_time{}, tracker_time{};
  int64_t i = 0;
  for (auto _ : state) {
    const cv::Mat& f = s.frames[static_cast<std::size_t>(i) % s.frames.size()];
    image_u8_t im{f.cols, f.rows, static_cast<int32_t>(f.step[0]), f.data};
    auto run_raw = [&] {
      const auto t0 = Clock::now();
      zarray_t* d = apriltag_detector_detect(raw.raw(), &im);
      benchmark::DoNotOptimize(zarray_size(d));
      apriltag_detections_destroy(d);
      raw_time += Clock::now() - t0;
    };
    auto run_tracker = [&] {
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(tracker.process(f, i, static_cast<double>(i) / 30.0).devices.size());
      tracker_time += Clock::now() - t0;
    };
    if (i % 2) {
      run_raw();
      run_tracker();
    } else {
      run_tracker();
      run_raw();
    }
    ++i;
  }
  state.counters["ratio"] = std::chrono::duration<double>(tracker_time).count() /
                            std::chrono::duration<double>(raw_time).count();
  state.counters["raw_ms"] = 1e3 * std::chrono::duration<double>(raw_time).count() / static_cast<double>(i);
  state.counters["tracker_ms"] = 1e3 * std::chrono::duration<double>(tracker_time).count() / static_cast<double>(i);
}

// The wrapper alone: apriltag through TagDetector::detect (corner order,
// half-pixel shift, sorting), no pose.
void BM_DetectorWrapper(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kFrames);
  TagDetector detector;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(s.frames[i++ % s.frames.size()]).size());
}

// The tracker without detection: poses, filters and states from the moving
// view's detections, frame after frame (what BM_TrackerFrame adds to
// BM_DetectorWrapper). Third argument: with the prior (1) or candidates every
// frame (0); fourth: the motion-model filter (1, the default) or One Euro (0).
void BM_TrackDetections(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), kFrames);
  TrackerOptions options;
  options.pose.use_prior = state.range(2) != 0;
  options.filter_model = state.range(3) != 0 ? FilterModel::MotionModel : FilterModel::OneEuro;
  RigTracker tracker(s.rig, s.cam, options);
  std::vector<std::vector<TagDetection>> detections;
  for (const auto& f : s.frames) detections.push_back(tracker.detector().detect(f));
  int64_t i = 0;
  for (auto _ : state) {
    const auto& d = detections[static_cast<std::size_t>(i) % detections.size()];
    benchmark::DoNotOptimize(tracker.process_detections(d, i, static_cast<double>(i) / 30.0).devices.size());
    ++i;
  }
}

// The pose step alone on one frame's detections: the world board, pen and
// PIP (IPPE_SQUARE candidates, then the weighted refinement when the third
// argument is 1), no detection.
void BM_RigPoses(benchmark::State& state) {
  Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  TagDetector detector;
  const auto detections = detector.detect(s.frame());
  std::size_t poses = 0;
  for (auto _ : state) {
    RigPoseOptions o;
    o.refine = state.range(2) != 0;
    poses = estimate_rig_pose(s.rig.world, detections, s.cam, o).has_value();
    for (const auto& d : s.rig.devices) poses += estimate_rig_pose(d.tags, detections, s.cam, o).has_value();
    benchmark::DoNotOptimize(poses);
  }
  state.counters["poses"] = static_cast<double>(poses);
}

void BM_EndToEnd640(benchmark::State& state) {
  Scene s(640, 480);
  RigTracker tracker(s.rig, s.cam);
  Construction c;
  ArSession session(tracker, c);
  OverlayOptions oo;
  oo.msaa_samples = static_cast<int>(state.range(0));
  Overlay overlay(s.cam, oo);
  cv::Mat bgr;
  cv::cvtColor(s.frame(), bgr, cv::COLOR_GRAY2BGR);
  // A few objects to draw.
  c.apply(nlohmann::json::parse(R"({"op": "point", "id": "A", "at": [0, 0, 0.05]})"));
  c.apply(nlohmann::json::parse(R"({"op": "point", "id": "B", "at": [0.1, 0.05, 0.08]})"));
  c.apply(nlohmann::json::parse(R"({"op": "line", "id": "l", "through": ["A", "B"]})"));
  c.apply(nlohmann::json::parse(R"({"op": "sphere", "id": "s", "center": "A", "point": "B"})"));
  int64_t i = 0;
  for (auto _ : state) {
    const auto out = session.process_frame(Frame{bgr, static_cast<double>(i) / 30.0, i});
    const cv::Mat composed = overlay.compose(bgr, out.tracked.world_from_camera, c, session.layer());
    benchmark::DoNotOptimize(composed.data);
    ++i;
  }
}

BENCHMARK(BM_RawApriltagDetect)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerOverRawPaired)->Args({640, 480, 1})->Args({640, 480, 0})->Args({1280, 720, 1})->Args({1280, 720, 0})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetectorWrapper)->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackDetections)->Args({640, 480, 1, 1})->Args({640, 480, 0, 1})->Args({640, 480, 1, 0})->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_RigPoses)->Args({640, 480, 1})->Args({640, 480, 0})->Unit(benchmark::kMicrosecond)->UseRealTime();
// Fixed work, for timing whole processes against each other (docs/benchmarks.md:
// raw detection and the tracker on the same 32 frames, 100 times over; one
// frame for the set-up's cost, which both share).
constexpr int kFixedFrames = 100 * kFrames;
BENCHMARK(BM_RawApriltagDetect)->Args({640, 480})->Args({1280, 720})->Iterations(kFixedFrames)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerFrame)->Args({640, 480})->Args({1280, 720})->Iterations(kFixedFrames)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RawApriltagDetect)->Args({640, 480})->Args({1280, 720})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
// Argument: the overlay's MSAA samples (1, the runtime's default, or 4).
BENCHMARK(BM_EndToEnd640)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace c3d::ar

BENCHMARK_MAIN();
