// The closed loop with the camera on the student's head (video see-through,
// Construct3D's main case): a synthetic session (sim/synth, the student half
// a metre from the scene) is filmed by a synthetic camera riding on hmd0 and
// tracked with a moving camera (a desk mat of world tags gives the camera's
// pose in nearly every frame). The runtime must recover the head's, pen's and
// PIP's poses (2 mm, 1 degree at about half a metre) and the script's
// construction, and its journal must replay; `c3d-ar synth-video --follow
// hmd0` and `c3d-ar run` do the same on the command line.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::ar {
namespace {

Eigen::Isometry3d pose_of(const journal::Sample& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(s.rot[0], s.rot[1], s.rot[2], s.rot[3]).normalized().toRotationMatrix();
  T.translation() = s.pos;
  return T;
}

/// Position (mm) and rotation (degrees) errors of one kind of pose, with the worst frame.
struct Errors {
  std::vector<double> mm, deg;
  int worst_frame = -1;
  std::string worst_note;
  void add(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, int frame, const std::string& note = "") {
    const double e = 1000 * (got.translation() - want.translation()).norm();
    if (mm.empty() || e > test::max_of(mm)) {
      worst_frame = frame;
      worst_note = note;
    }
    mm.push_back(e);
    deg.push_back(test::angle_deg(got.linear(), want.linear()));
  }
  void print(const char* what) const {
    std::printf("  %-22s %4zu poses: p95 %.2f mm %.2f deg, max %.2f mm %.2f deg (worst position: frame %d %s)\n", what,
                mm.size(), test::p95(mm), test::p95(deg), test::max_of(mm), test::max_of(deg), worst_frame,
                worst_note.c_str());
  }
};

std::string tags_note(const std::vector<int>& tags, double rms_px, double distance) {
  std::string s = "tags";
  for (int t : tags) s += " " + std::to_string(t);
  char buf[64];
  std::snprintf(buf, sizeof buf, ", %.2f px rms, %.2f m", rms_px, distance);
  return s + buf;
}

/// The synthesis of the desk script with the student half a metre from its points.
sim::synth::SynthOptions near_student() {
  sim::synth::SynthOptions so;
  so.rate = 60;
  so.viewing_distance = 0.3;  // the eyes 0.48-0.50 m from the clicked points (docs/synth.md)
  return so;
}

TEST(ArClosedLoopHmd, HeadCameraVideoOfASessionGivesItsPosesAndItsConstruction) {
  const auto [synth, truth] = test::synthesize_desk_session(near_student(), "closed_loop_hmd");
  ASSERT_TRUE(synth.exact);

  const std::string dir = std::string(C3D_SOURCE_DIR) + "/recordings/ar/";
  const Rig rig = read_rig_file(dir + "hmd_closed_loop_rig.json");
  ASSERT_EQ(rig.camera_device, "hmd0");
  const CameraModel cam = read_camera_file(dir + "synthetic_1280x720.yml");
  SyntheticCameraOptions co;
  co.follow_device = "hmd0";
  SyntheticCamera camera(rig, cam, co);

  // A moving camera (static_camera off), the tracker's default filters: the
  // journaled session is what a class would get.
  TrackerOptions to;
  RigTracker tracker(rig, cam, to);
  Construction construction;
  std::vector<journal::Record> journaled;
  ArSession ar(tracker, construction, [&](const journal::Record& r) { journaled.push_back(r); });
  const double fps = 20;
  const int frames = static_cast<int>(truth.end_time() * fps);
  Errors head, pen, pip, at_rest;
  int board_frames = 0;
  double near = 1e9, far = 0;  // camera to the pen's tip and the PIP's centre
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    const auto image = camera.frame_at(truth, t);
    ASSERT_TRUE(image.has_value());
    const auto out = ar.process_frame(Frame{*image, t, i});
    const auto true_camera = camera.camera_pose_at(truth, t);
    ASSERT_TRUE(true_camera.has_value());
    if (!out.tracked.world_visible) continue;
    ++board_frames;
    // (a) The head: the raw camera pose in the HMD convention of its samples
    // against the session's hmd0 (the head hardly ever rests, so the
    // filtered samples lag it by design).
    if (const auto hmd = truth.pose_at("hmd0", t))
      head.add(pose_of(camera_sample(rig.camera_device, *out.tracked.raw_world_from_camera, t)), *hmd, i);
    // (b) Pen and PIP in the world frame.
    for (const auto& d : out.tracked.devices) {
      const auto expected = truth.pose_at(d.device, t);
      const auto before = truth.pose_at(d.device, t - 0.2);
      if (!expected) continue;
      const double distance = (expected->translation() - true_camera->translation()).norm();
      near = std::min(near, distance);
      far = std::max(far, distance);
      (d.device == "pen0" ? pen : pip)
          .add(d.raw_world_from_device, *expected, i, tags_note(d.tags, d.rms_px, distance));
      // At rest for 0.2 s the device's filter has caught up, even while the head turns.
      if (before && (before->translation() - expected->translation()).norm() < 1e-4)
        at_rest.add(d.world_from_device, *expected, i, d.device);
    }
  }
  std::printf("HMD closed loop: %d frames at %.0f fps, board in %d, pen and PIP %.2f-%.2f m from the camera\n", frames,
              fps, board_frames, near, far);
  head.print("hmd0 (raw camera pose)");
  pen.print("pen (raw)");
  pip.print("PIP (raw)");
  at_rest.print("pen and PIP at rest (filtered)");

  // The board gives the camera's pose in nearly every frame.
  EXPECT_GE(board_frames, frames - frames / 50);
  EXPECT_GT(pen.mm.size() + pip.mm.size(), static_cast<std::size_t>(1.8 * frames));
  for (const Errors* e : {&head, &pen, &pip, &at_rest}) {
    EXPECT_LT(test::p95(e->mm), 2.0);
    EXPECT_LT(test::p95(e->deg), 1.0);
  }
  // Every pose, not only 95 %, the head's too: a board tag half hidden by
  // the PIP is decoded on the panel's edge with corners 4 px off; it is
  // dropped as an outlier (RigPoseOptions::outlier_tag_rms_px; the head's
  // worst frame was 2.3 mm before, and 3 frames had no board pose).
  for (const Errors* e : {&head, &pen, &pip, &at_rest}) {
    EXPECT_LT(test::max_of(e->mm), 2.0);
    EXPECT_LT(test::max_of(e->deg), 1.0);
  }

  // (c) The construction: the same commands (ops and inputs), the points within 2 mm.
  ASSERT_EQ(ar.layer().command_count(), static_cast<int64_t>(synth.commands));
  test::expect_same_construction(construction, synth.command_records, 0.002);
  // (d) The journal replays: `c3d replay --verify` gives every recorded hash.
  test::expect_replay_verifies(rig, cam, journaled, construction, "c3d_ar_closed_loop_hmd");
}

/// Runs a command line (stderr into stdout): its exit code and output.
std::pair<int, std::string> shell(const std::string& command, const std::filesystem::path& log) {
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// The same loop through the tools: `c3d-ar synth-video --follow hmd0` films a
// synthesized session from the head, `c3d-ar run --images` tracks it with a
// moving camera, and the head samples it journals are the session's.
TEST(ArClosedLoopHmd, SynthVideoFollowingTheHeadIsTrackedByRun) {
  namespace fs = std::filesystem;
  const std::string tool = std::string(C3D_BINARY_DIR) + "/bin/c3d-ar";
  ASSERT_TRUE(fs::exists(tool)) << "build the c3d-ar target";
  const fs::path dir = fs::temp_directory_path() / ("c3d_ar_hmd_cli_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::istringstream text(R"({"op": "point", "id": "A", "at": [0.0, 0.02, 0.08]})");
  auto so = near_student();
  so.rate = 30;
  const auto script = sim::synth::parse_script(text, "one_point");
  sim::synth::synthesize_to_file(script, so, (dir / "s.sqlite").string());
  const std::string rig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/hmd_closed_loop_rig.json";
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/synthetic_1280x720.yml";
  const auto v = shell(tool + " synth-video " + (dir / "s.sqlite").string() + " --rig " + rig + " --calib " + cam +
                           " -o " + (dir / "video").string() + " --fps 4 --follow hmd0",
                       dir / "log");
  ASSERT_EQ(v.first, 0) << v.second;
  const auto r = shell(tool + " run --images " + (dir / "video").string() + " --fps 4 --no-filter --no-latency --calib " +
                           cam + " --rig " + rig + " --record " + (dir / "r.sqlite").string(),
                       dir / "log");
  ASSERT_EQ(r.first, 0) << r.second;
  const int n = std::stoi(r.second.substr(r.second.find("frames ") + 7));
  EXPECT_GE(n, 10);  // a 3 s session at 4 fps
  EXPECT_NE(r.second.find("(board tracked in " + std::to_string(n) + ")"), std::string::npos) << r.second;

  std::vector<journal::Sample> session, tracked;
  journal::open_journal_reader((dir / "s.sqlite").string())->for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* s = std::get_if<journal::Sample>(&rec)) session.push_back(*s);
    return true;
  });
  journal::open_journal_reader((dir / "r.sqlite").string())->for_each(0, [&](std::size_t, const journal::Record& rec) {
    if (const auto* s = std::get_if<journal::Sample>(&rec); s && s->device == "hmd0") tracked.push_back(*s);
    return true;
  });
  const DeviceTrajectory truth(session);
  Errors head;
  for (const auto& s : tracked)
    if (const auto want = truth.pose_at("hmd0", s.t)) head.add(pose_of(s), *want, 0);
  head.print("c3d-ar run: hmd0");
  EXPECT_EQ(static_cast<int>(head.mm.size()), n);
  EXPECT_LT(test::p95(head.mm), 2.0);
  EXPECT_LT(test::p95(head.deg), 1.0);
  EXPECT_LT(test::max_of(head.mm), 2.0);
  EXPECT_LT(test::max_of(head.deg), 1.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace c3d::ar
