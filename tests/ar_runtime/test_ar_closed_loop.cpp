// The closed loop without hardware: a synthetic session (sim/synth) is filmed
// by a synthetic table camera (tags as textured quads through the sim's
// OSMesa renderer); the runtime tracks the video, feeds the interaction
// layer, and must recover the devices' poses (2 mm, 1 degree at about half a
// metre) and the script's construction.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::ar {
namespace {

TEST(ArClosedLoop, SyntheticVideoOfASessionGivesItsPosesAndItsConstruction) {
  sim::synth::SynthOptions so;
  so.rate = 60;
  const auto [synth, truth] = test::synthesize_desk_session(so, "closed_loop");

  const Rig rig = read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json");
  const CameraModel cam = CameraModel::from_fov(1280, 720, 75.0);
  SyntheticCameraOptions co;
  co.world_from_camera = camera_looking_at({-0.04, -0.66, 0.5}, {-0.15, -0.21, 0.06});
  SyntheticCamera camera(rig, cam, co);

  TrackerOptions to;
  to.static_camera = true;
  RigTracker tracker(rig, cam, to);
  Construction construction;
  std::vector<journal::Record> journaled;
  ArSession ar(tracker, construction, [&](const journal::Record& r) { journaled.push_back(r); });
  const double fps = 30;
  const int frames = static_cast<int>(truth.end_time() * fps);
  std::vector<double> raw_mm, raw_deg;
  double rest_mm = 0, rest_deg = 0;
  int rest_poses = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    const auto image = camera.frame_at(truth, t);
    ASSERT_TRUE(image.has_value());
    const auto out = ar.process_frame(Frame{*image, t, i});
    for (const auto& d : out.tracked.devices) {
      const auto expected = truth.pose_at(d.device, t);
      const auto before = truth.pose_at(d.device, t - 0.2);
      if (!expected) continue;
      raw_mm.push_back(1000 * (d.raw_world_from_device.translation() - expected->translation()).norm());
      raw_deg.push_back(test::angle_deg(d.raw_world_from_device.linear(), expected->linear()));
      // At rest for 0.2 s the filter has caught up: the filtered pose must agree too.
      if (before && (before->translation() - expected->translation()).norm() < 1e-4) {
        ++rest_poses;
        rest_mm = std::max(rest_mm, 1000 * (d.world_from_device.translation() - expected->translation()).norm());
        rest_deg = std::max(rest_deg, test::angle_deg(d.world_from_device.linear(), expected->linear()));
      }
    }
  }
  using test::p95;
  const double max_mm = test::max_of(raw_mm);
  const double max_deg = test::max_of(raw_deg);
  std::printf("closed loop: %d frames, %zu device poses: raw p95 %.2f mm %.2f deg, max %.2f mm %.2f deg; "
              "%d at rest: filtered max %.2f mm %.2f deg\n",
              frames, raw_mm.size(), p95(raw_mm), p95(raw_deg), max_mm, max_deg, rest_poses, rest_mm, rest_deg);
  // Pen and PIP tracked in nearly every frame.
  EXPECT_GT(raw_mm.size(), static_cast<std::size_t>(1.8 * frames));
  EXPECT_LT(p95(raw_mm), 2.0);
  EXPECT_LT(p95(raw_deg), 1.0);
  // Every raw pose, not only 95 %: a tag cut by the image border (once
  // 10.5 mm) is not used, and corners are weighted by their edges' lengths
  // (grazing pen tags once gave 2.3 mm; now 1.4 mm).
  EXPECT_LT(max_mm, 2.0);
  EXPECT_LT(max_deg, 1.0);
  EXPECT_GT(rest_poses, frames / 2);
  EXPECT_LT(rest_mm, 2.0);
  EXPECT_LT(rest_deg, 1.0);

  // The construction: the same commands (ops and inputs), the points within 2 mm.
  ASSERT_EQ(ar.layer().command_count(), static_cast<int64_t>(synth.commands));
  test::expect_same_construction(construction, synth.command_records, 0.002);

  // The session journals and replays like any other: `c3d replay --verify`
  // reproduces every recorded hash and ends at this construction's.
  // And grades like any other: the pen's first three points are the desk
  // exercise's given A, B and C (mapped by creation order, moved back to
  // their given places), its line through A and B is constructed, so it
  // follows when the grader moves them; the circle was never made.
  test::expect_replay_verifies(rig, cam, journaled, construction, "c3d_ar_closed_loop", [](const std::string& path) {
    const std::string exercise = std::string(C3D_SOURCE_DIR) + "/recordings/ar/desk_line_exercise.json";
    const std::string result = path + ".grade.json";
    const int code = std::system((std::string(C3D_GRADE_BINARY) + " " + exercise + " " + path + " --quiet --json " +
                                  result + " > /dev/null 2>&1").c_str());
    ASSERT_EQ(code, 0);
    std::ifstream in(result);
    const auto j = nlohmann::json::parse(in);
    std::filesystem::remove(result);
    const auto& tasks = j["sessions"][0]["tasks"];
    ASSERT_EQ(tasks.size(), 2u);
    EXPECT_EQ(tasks[0]["status"], "correct") << tasks[0].dump();
    EXPECT_EQ(tasks[1]["status"], "missing") << tasks[1].dump();
  });
}

}  // namespace
}  // namespace c3d::ar
