// The closed loop without hardware: a synthetic session (sim/synth) is filmed
// by a synthetic table camera (tags as textured quads through the sim's
// OSMesa renderer); the runtime tracks the video, feeds the interaction
// layer, and must recover the devices' poses (2 mm, 1 degree at about half a
// metre) and the script's construction.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <sstream>
#include <variant>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::ar {
namespace {

class MemoryWriter final : public journal::JournalWriter {
 public:
  void write_header(const journal::SessionHeader& h) override { header = h; }
  void append(const journal::Record& r) override { records.push_back(r); }
  void append_checkpoint(const journal::Checkpoint&) override {}
  void flush() override {}
  journal::SessionHeader header;
  std::vector<journal::Record> records;
};

const char* kScript = R"({"op": "point", "id": "A", "at": [-0.06, 0.02, 0.08]}
{"op": "point", "id": "B", "at": [0.06, 0.0, 0.1]}
{"op": "point", "id": "C", "at": [0.0, 0.08, 0.06]}
{"op": "line", "id": "AB", "through": ["A", "B"]}
)";

TEST(ArClosedLoop, SyntheticVideoOfASessionGivesItsPosesAndItsConstruction) {
  std::istringstream script_text(kScript);
  const auto script = sim::synth::parse_script(script_text, "closed_loop");
  sim::synth::SynthOptions so;
  so.rate = 60;
  MemoryWriter session;
  const auto synth = sim::synth::synthesize(script, so, session);
  std::vector<journal::Sample> samples;
  for (const auto& r : session.records)
    if (const auto* s = std::get_if<journal::Sample>(&r)) samples.push_back(*s);
  const DeviceTrajectory truth(samples);

  const Rig rig = read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json");
  const CameraModel cam = CameraModel::from_fov(1280, 720, 75.0);
  SyntheticCameraOptions co;
  co.world_from_camera = test::look_at({-0.04, -0.66, 0.5}, {-0.15, -0.21, 0.06});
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
  auto p95 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(0.95 * static_cast<double>(v.size() - 1))];
  };
  const double max_mm = *std::max_element(raw_mm.begin(), raw_mm.end());
  const double max_deg = *std::max_element(raw_deg.begin(), raw_deg.end());
  std::printf("closed loop: %d frames, %zu device poses: raw p95 %.2f mm %.2f deg, max %.2f mm %.2f deg; "
              "%d at rest: filtered max %.2f mm %.2f deg\n",
              frames, raw_mm.size(), p95(raw_mm), p95(raw_deg), max_mm, max_deg, rest_poses, rest_mm, rest_deg);
  // Pen and PIP tracked in nearly every frame.
  EXPECT_GT(raw_mm.size(), static_cast<std::size_t>(1.8 * frames));
  EXPECT_LT(p95(raw_mm), 2.0);
  EXPECT_LT(p95(raw_deg), 1.0);
  // Every raw pose, not only 95 %: the worst frames are now three pen tags
  // seen at 40-70 degrees with 700-2000 px2 each, whose corners are off by
  // 0.3-0.5 px RMS even at the true pose; 11 cm from the tags to the tip
  // that is up to 2.3 mm (dropping the grazing tags was tried: p95 worse,
  // max no better). A tag cut by the image border (once 10.5 mm) is no
  // longer used (RigPoseOptions::border_margin_px).
  EXPECT_LT(max_mm, 2.5);
  EXPECT_LT(max_deg, 1.0);
  EXPECT_GT(rest_poses, frames / 2);
  EXPECT_LT(rest_mm, 2.0);
  EXPECT_LT(rest_deg, 1.0);

  // The construction: the same commands (ops and inputs), the points within 2 mm.
  Construction expected;
  for (const auto& c : synth.command_records) expected.apply(c.command);
  ASSERT_EQ(ar.layer().command_count(), static_cast<int64_t>(synth.commands));
  const auto got = construction_to_json(construction)["objects"];
  const auto want = construction_to_json(expected)["objects"];
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k]["id"], want[k]["id"]);
    EXPECT_EQ(got[k]["op"], want[k]["op"]);
    EXPECT_EQ(got[k]["kind"], want[k]["kind"]);
    if (want[k]["kind"] == "point") {
      auto v = [](const nlohmann::ordered_json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); };
      const Vec3 a = v(got[k]["point"]), b = v(want[k]["point"]);
      EXPECT_LT((a - b).norm(), 0.002) << got[k].dump() << " vs " << want[k].dump();
    } else if (want[k].contains("through")) {
      EXPECT_EQ(got[k]["through"], want[k]["through"]);
    }
  }

  // The session journals and replays like any other: `c3d replay --verify`
  // reproduces every recorded hash and ends at this construction's.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("c3d_ar_closed_loop_" + std::to_string(getpid()) + ".sqlite")).string();
  std::filesystem::remove(path);
  {
    journal::SqliteJournalWriter w(path);
    w.write_header(ar_session_header(rig, cam, "synthetic camera"));
    for (const auto& r : journaled) w.append(r);
    w.close();
  }
  FILE* p = popen((std::string(C3D_BINARY) + " replay --verify --hash " + path + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << out;
  EXPECT_NE(out.find(state_hash(construction)), std::string::npos) << out;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace c3d::ar
