#pragma once
// Shared pieces of the AR runtime's tests: a rig like shared/spec/rig.md's
// example, a 640x480 camera, poses looking down at the desk, and frames
// painted by homography (quad_painter.h); for the closed loops, a journal in
// memory, percentiles, the construction compared with a synthesis's, and
// `c3d replay --verify` of what a session journaled.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/calibration.h"
#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/quad_painter.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/synthetic_camera.h"
#include "c3d/ar_runtime/tag_scene.h"
#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "c3d/sim/synth/synthesize.h"
#include "test_helpers.h"

namespace c3d::ar::test {

/// World board of four 8 cm tags, a pen with a top tag and a button marker,
/// a PIP with two tags.
inline Rig example_rig() {
  return parse_rig(nlohmann::ordered_json::parse(R"({
    "family": "tag36h11",
    "world": {"tags": [
      {"id": 0, "size": 0.08, "center": [-0.06, 0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 1, "size": 0.08, "center": [0.06, 0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 2, "size": 0.08, "center": [-0.06, -0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 3, "size": 0.08, "center": [0.06, -0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]}]},
    "devices": {
      "pen0": {"tags": [{"id": 10, "size": 0.04, "center": [-0.07, 0.0, 0.005], "x": [1, 0, 0], "y": [0, 1, 0]}],
               "button": {"tag": 11, "size": 0.03, "center": [-0.125, 0.0, 0.005], "x": [1, 0, 0], "y": [0, 1, 0]}},
      "pip0": {"tags": [{"id": 30, "size": 0.05, "center": [-0.05, 0.0, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
                        {"id": 31, "size": 0.05, "center": [0.05, 0.0, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]}]}
    },
    "camera_device": "hmd0"
  })"));
}

inline CameraModel test_camera(int width = 640, int height = 480) {
  return CameraModel::from_fov(width, height, 60.0).scaled(1.0);
}

inline Eigen::Isometry3d pose(const Vec3& p, double angle_deg = 0, const Vec3& axis = Vec3::UnitZ()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  T.translation() = p;
  return T;
}

inline double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

/// The frame a camera at world_from_camera sees of the rig with these device poses.
inline cv::Mat paint_rig(const TagScene& scene, const CameraModel& camera, const Eigen::Isometry3d& world_from_camera,
                         const std::map<std::string, Eigen::Isometry3d>& devices,
                         const std::set<std::string>& pressed = {}) {
  return paint_quads(camera, world_from_camera.inverse(), scene.quads(devices, pressed));
}

using c3d::test::MemoryJournalWriter;  // test_helpers.h

inline std::vector<journal::Sample> samples_of(const std::vector<journal::Record>& records) {
  std::vector<journal::Sample> out;
  for (const auto& r : records)
    if (const auto* s = std::get_if<journal::Sample>(&r)) out.push_back(*s);
  return out;
}

/// The 95th percentile (the value below which 95 % of the others lie).
inline double p95(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(0.95 * static_cast<double>(v.size() - 1))];
}
inline double max_of(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

/// A session's construction against the one a synthesis's commands build:
/// the same objects (ids, ops, kinds, inputs), points within `tolerance` metres.
inline void expect_same_construction(const Construction& got_c, const std::vector<journal::CommandRecord>& commands,
                                     double tolerance) {
  Construction expected;
  for (const auto& c : commands) expected.apply(c.command);
  const auto got = construction_to_json(got_c)["objects"];
  const auto want = construction_to_json(expected)["objects"];
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k]["id"], want[k]["id"]);
    EXPECT_EQ(got[k]["op"], want[k]["op"]);
    EXPECT_EQ(got[k]["kind"], want[k]["kind"]);
    if (want[k]["kind"] == "point") {
      auto v = [](const nlohmann::ordered_json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); };
      const Vec3 a = v(got[k]["point"]), b = v(want[k]["point"]);
      EXPECT_LT((a - b).norm(), tolerance) << got[k].dump() << " vs " << want[k].dump();
    } else if (want[k].contains("through")) {
      EXPECT_EQ(got[k]["through"], want[k]["through"]);
    }
  }
}

/// Writes what an AR session journaled (with its header) to a SQLite journal
/// and runs `c3d replay --verify --hash` on it: every recorded hash must be
/// reproduced and the replay must end at `construction`'s hash.
/// `also` runs on the journal's path before it is removed (to grade it, say).
inline void expect_replay_verifies(const Rig& rig, const CameraModel& cam, const std::vector<journal::Record>& journaled,
                                   const Construction& construction, const std::string& name,
                                   const std::function<void(const std::string&)>& also = {}) {
  const std::string path =
      (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()) + ".sqlite")).string();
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
  if (also) also(path);
  std::filesystem::remove(path);
}

/// Views of a chessboard in z = 0 from cameras around it.
inline std::vector<cv::Mat> chessboard_views(const CameraModel& ideal, const ChessboardSpec& spec) {
  const cv::Mat tex = chessboard_texture(spec, 20);
  const double w = spec.square * (spec.inner_corners.width + 3), h = spec.square * (spec.inner_corners.height + 3);
  TexturedQuad board{tex, {Vec3(-w / 2, h / 2, 0), Vec3(w / 2, h / 2, 0), Vec3(w / 2, -h / 2, 0), Vec3(-w / 2, -h / 2, 0)}};
  const std::vector<std::pair<Vec3, Vec3>> eyes{
      {{0, -0.05, 0.45}, {0, 0, 0}},     {{0.2, -0.2, 0.35}, {0.02, 0, 0}}, {{-0.2, -0.15, 0.35}, {0, 0.02, 0}},
      {{0.05, 0.25, 0.35}, {0, 0, 0}},   {{-0.25, 0.1, 0.3}, {0, -0.02, 0}}, {{0.25, 0.05, 0.32}, {0, 0, 0}},
      {{0.0, -0.3, 0.3}, {0.03, 0.03, 0}}, {{0.1, 0.1, 0.4}, {-0.03, 0, 0}}};
  std::vector<cv::Mat> out;
  for (const auto& [eye, target] : eyes) {
    PaintOptions o;
    o.gray = true;
    o.background = cv::Scalar(128, 128, 128);
    out.push_back(paint_quads(ideal, camera_looking_at(eye, target, Vec3::UnitY()).inverse(), {board}, o));
  }
  return out;
}

/// The closed loops' construction: three points on the desk and the line
/// through the first two (recordings/ar/desk_line_exercise.json's points).
inline constexpr const char* kDeskScript = R"({"op": "point", "id": "A", "at": [-0.06, 0.02, 0.08]}
{"op": "point", "id": "B", "at": [0.06, 0.0, 0.1]}
{"op": "point", "id": "C", "at": [0.0, 0.08, 0.06]}
{"op": "line", "id": "AB", "through": ["A", "B"]}
)";

/// kDeskScript performed by sim/synth: what it did and where every device was.
struct DeskSession {
  sim::synth::SynthResult synth;
  DeviceTrajectory truth;
};

inline DeskSession synthesize_desk_session(const sim::synth::SynthOptions& options, const std::string& name) {
  std::istringstream text(kDeskScript);
  MemoryJournalWriter session;
  auto synth = sim::synth::synthesize(sim::synth::parse_script(text, name), options, session);
  return {std::move(synth), DeviceTrajectory(samples_of(session.records))};
}

}  // namespace c3d::ar::test
