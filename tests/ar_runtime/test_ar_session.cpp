// The session loop on recorded detections: lost and regained rigs (events,
// bridged misses, a pressed pen released where it was lost), samples in the
// device conventions of session.md, the button marker clicking a point, and
// re-running a session from its ar_frame records.
#include <variant>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/desktop_keys.h"
#include "c3d/core/state_hash.h"

namespace c3d::ar {
namespace {

using test::example_rig;
using test::pose;

struct Recorded {
  std::vector<journal::Record> records;
  RecordSink sink() {
    return [this](const journal::Record& r) { records.push_back(r); };
  }
  std::vector<journal::EventRecord> events(const std::string& key) const {
    std::vector<journal::EventRecord> out;
    for (const auto& r : records)
      if (const auto* e = std::get_if<journal::EventRecord>(&r); e && e->key == key) out.push_back(*e);
    return out;
  }
  std::vector<journal::Sample> samples(const std::string& device) const {
    std::vector<journal::Sample> out;
    for (const auto& r : records)
      if (const auto* s = std::get_if<journal::Sample>(&r); s && s->device == device) out.push_back(*s);
    return out;
  }
};

struct Fixture {
  Rig rig = example_rig();
  TagScene scene{rig};
  CameraModel cam = test::test_camera();
  Eigen::Isometry3d world_from_camera = camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0});
  std::map<std::string, Eigen::Isometry3d> devices{{"pen0", pose({-0.12, 0.05, 0.06}, 25)},
                                                   {"pip0", pose({0.1, -0.14, 0.03}, -15)}};
  std::vector<TagDetection> detect(const std::set<std::string>& pressed = {}) {
    TagDetector d;
    return d.detect(test::paint_rig(scene, cam, world_from_camera, devices, pressed));
  }
};

std::vector<TagDetection> without(std::vector<TagDetection> ds, std::initializer_list<int> ids) {
  std::erase_if(ds, [&](const TagDetection& d) { return std::find(ids.begin(), ids.end(), d.id) != ids.end(); });
  return ds;
}

TEST(ArSession, LosingAndRegainingThePenIsRecordedAndShortMissesAreBridged) {
  Fixture fx;
  const auto all = fx.detect({"pen0"});  // with the button marker: pressed
  TrackerOptions o;
  o.lost_after_frames = 3;
  RigTracker tracker(fx.rig, fx.cam, o);
  Construction c;
  Recorded rec;
  ArSession session(tracker, c, rec.sink());
  for (int i = 0; i < 14; ++i) {
    const bool pen_hidden = i >= 5 && i < 10;
    session.process_detections(pen_hidden ? without(all, {10, 11}) : all, i, i / 30.0);
  }
  const auto changes = rec.events(kTrackingRecordKey);
  std::vector<std::string> seen;
  for (const auto& e : changes)
    seen.push_back(e.data["device"].get<std::string>() + " " + e.data["state"].get<std::string>() + " " +
                   std::to_string(e.data["frame"].get<int>()) + " " + std::to_string(e.data["missed_frames"].get<int>()));
  EXPECT_EQ(seen, (std::vector<std::string>{"hmd0 acquired 0 0", "pen0 acquired 0 0", "pip0 acquired 0 0",
                                            "pen0 lost 7 3", "pen0 regained 10 5"}));
  const auto pen = rec.samples("pen0");
  // Frames 0-4 and 10-13 have pen samples, plus the release at frame 7.
  ASSERT_EQ(pen.size(), 5u + 1u + 4u);
  EXPECT_EQ(pen[4].buttons, 1);
  EXPECT_EQ(pen[5].buttons, 0);          // released ...
  EXPECT_DOUBLE_EQ(pen[5].t, 7 / 30.0);  // ... when it was declared lost
  EXPECT_EQ(pen[5].pos, pen[4].pos);     // ... where it was last seen
  EXPECT_EQ(pen[6].buttons, 1);
  EXPECT_EQ(rec.samples("hmd0").size(), 14u);
  EXPECT_EQ(rec.events(kFrameRecordKey).size(), 14u);
}

TEST(ArSession, TheWorldBoardHiddenLosesEverythingUnlessTheCameraIsStatic) {
  Fixture fx;
  const auto all = fx.detect();
  for (bool static_camera : {false, true}) {
    TrackerOptions o;
    o.static_camera = static_camera;
    RigTracker tracker(fx.rig, fx.cam, o);
    Construction c;
    Recorded rec;
    ArSession session(tracker, c, rec.sink());
    for (int i = 0; i < 8; ++i) session.process_detections(i >= 2 ? without(all, {0, 1, 2, 3}) : all, i, i / 30.0);
    EXPECT_EQ(rec.samples("hmd0").size(), 2u);
    EXPECT_EQ(rec.samples("pen0").size(), static_camera ? 8u : 2u) << static_camera;
    bool pen_lost = false;
    for (const auto& e : rec.events(kTrackingRecordKey))
      pen_lost = pen_lost || (e.data["device"] == "pen0" && e.data["state"] == "lost");
    EXPECT_EQ(pen_lost, !static_camera);
  }
}

TEST(ArSession, SamplesFollowTheDeviceConventions) {
  Fixture fx;
  TrackerOptions o;
  o.filter = false;
  RigTracker tracker(fx.rig, fx.cam, o);
  Construction c;
  ArSession session(tracker, c);
  const auto out = session.process_detections(fx.detect(), 0, 0.0);
  ASSERT_EQ(out.samples.size(), 3u);
  EXPECT_EQ(out.samples[0].device, "hmd0");
  // The HMD looks along its -z: the camera's optical axis.
  const journal::Sample& hmd = out.samples[0];
  const Eigen::Quaterniond q(hmd.rot[0], hmd.rot[1], hmd.rot[2], hmd.rot[3]);
  const Vec3 forward = fx.world_from_camera.linear().col(2);
  EXPECT_LT((q * Vec3(0, 0, -1) - forward).norm(), 4e-3);
  EXPECT_LT((q * Vec3(0, 1, 0) + fx.world_from_camera.linear().col(1)).norm(), 4e-3);
  EXPECT_LT((hmd.pos - fx.world_from_camera.translation()).norm(), 2e-3);
  EXPECT_GE(hmd.rot[0], 0.0);
  EXPECT_EQ(out.samples[1].device, "pen0");
  EXPECT_LT((out.samples[1].pos - fx.devices.at("pen0").translation()).norm(), 2e-3);
  EXPECT_EQ(out.samples[1].buttons, 0);
}

TEST(ArSession, ButtonMarkerClicksPointModeOnAndAPointAndReRunningTheDetectionsGivesTheSameCommands) {
  Fixture fx;
  // Where the PIP's Point button is in the world, from the layer's own layout.
  Construction probe_c;
  interaction::InteractionLayer probe(probe_c);
  std::optional<Vec2> button;
  for (const auto& w : probe.widgets(0))
    if (w.name == "sys:point") button = w.rect.center();
  ASSERT_TRUE(button.has_value());
  const Eigen::Isometry3d pip = fx.devices.at("pip0");
  Eigen::Isometry3d at_button = pip;
  at_button.translation() = pip * Vec3(button->x(), button->y(), 0.01);
  const Eigen::Isometry3d in_space = pose({0.0, 0.12, 0.05});
  std::vector<std::vector<TagDetection>> frames;
  auto add = [&](const Eigen::Isometry3d& pen, bool pressed, int n) {
    fx.devices["pen0"] = pen;
    const auto ds = pressed ? fx.detect({"pen0"}) : fx.detect();
    for (int i = 0; i < n; ++i) frames.push_back(ds);
  };
  add(at_button, false, 8);
  add(at_button, true, 3);
  add(at_button, false, 3);
  add(in_space, false, 8);
  add(in_space, true, 3);
  add(in_space, false, 3);
  auto run = [&](Recorded& rec, const std::vector<std::vector<TagDetection>>& input) {
    RigTracker tracker(fx.rig, fx.cam);
    Construction c;
    ArSession session(tracker, c, rec.sink());
    for (std::size_t i = 0; i < input.size(); ++i)
      session.process_detections(input[i], static_cast<int64_t>(i), i / 30.0);
    return state_hash(c);
  };
  Recorded first;
  const std::string hash = run(first, frames);
  std::vector<journal::CommandRecord> commands;
  for (const auto& r : first.records)
    if (const auto* cmd = std::get_if<journal::CommandRecord>(&r)) commands.push_back(*cmd);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].command["op"], "point");
  const auto& at = commands[0].command["at"];
  EXPECT_LT((Vec3(at[0].get<double>(), at[1].get<double>(), at[2].get<double>()) - in_space.translation()).norm(), 0.002);
  // Re-run from the journaled detections alone: the same records, the same construction.
  std::vector<std::vector<TagDetection>> replayed;
  for (const auto& e : first.events(kFrameRecordKey)) replayed.push_back(detections_of(e));
  ASSERT_EQ(replayed.size(), frames.size());
  Recorded second;
  EXPECT_EQ(run(second, replayed), hash);
  EXPECT_EQ(first.records.size(), second.records.size());
}

TEST(ArSession, WindowButtonPressesPen0) {
  Fixture fx;
  RigTracker tracker(fx.rig, fx.cam);
  Construction c;
  ArSession session(tracker, c);
  ButtonInput b;
  b.mouse = true;
  const auto out = session.process_detections(fx.detect(), 0, 0.0, b);
  ASSERT_EQ(out.samples.size(), 3u);
  EXPECT_EQ(out.samples[1].device, "pen0");
  EXPECT_EQ(out.samples[1].buttons, 1);
  EXPECT_EQ(out.samples[2].buttons, 0);  // the PIP has no button
}

TEST(ArDesktopKeys, OpenCvKeyCodesMapToTheDesktopRigsKeys) {
  EXPECT_EQ(desktop_key_name(0xff51), "left");
  EXPECT_EQ(desktop_key_name(0xff53), "right");
  EXPECT_EQ(desktop_key_name(0xff52), "up");
  EXPECT_EQ(desktop_key_name(0xff54), "down");
  EXPECT_EQ(desktop_key_name(0xff55), "page_up");
  EXPECT_EQ(desktop_key_name(0xff56), "page_down");
  EXPECT_EQ(desktop_key_name(0xff50), "home");
  EXPECT_EQ(desktop_key_name(0xff57), "end");
  EXPECT_EQ(desktop_key_name(0x1000012), "left");  // Qt
  EXPECT_EQ(desktop_key_name(0x1000017), "page_down");
  EXPECT_EQ(desktop_key_name(' '), "space");
  for (const char* k : {"0", "1", "w", "e", "d", "g", "t", "r"}) EXPECT_EQ(desktop_key_name(k[0]), k);
  EXPECT_EQ(desktop_key_name('W'), "w");
  EXPECT_FALSE(desktop_key_name('x').has_value());
  EXPECT_FALSE(desktop_key_name(-1).has_value());  // no key within the wait
  EXPECT_TRUE(is_quit_key(27));
  EXPECT_TRUE(is_quit_key('q'));
  EXPECT_FALSE(is_quit_key('w'));
  EXPECT_FALSE(is_quit_key(-1));
  ToggleButton space;
  EXPECT_TRUE(space.press());
  EXPECT_FALSE(space.press());
}

TEST(ArDesktopKeys, GtkCodesWithModifierBitsAndQtSpecialKeysMapAsTheyShould) {
  // OpenCV's GTK backend returns keysym | modifier state << 16.
  constexpr int kShift = 0x1 << 16, kCapsLock = 0x2 << 16, kNumLock = 0x10 << 16;
  EXPECT_EQ(desktop_key_name(0xff51 | kNumLock), "left");
  EXPECT_EQ(desktop_key_name(0xff55 | kNumLock | kCapsLock), "page_up");
  EXPECT_EQ(desktop_key_name(' ' | kCapsLock), "space");
  EXPECT_EQ(desktop_key_name('W' | kShift), "w");
  EXPECT_EQ(desktop_key_name('1' | kNumLock), "1");
  EXPECT_FALSE(desktop_key_name('x' | kNumLock).has_value());
  EXPECT_TRUE(is_quit_key(27 | kNumLock));
  EXPECT_TRUE(is_quit_key('Q' | kShift | kCapsLock));
  EXPECT_FALSE(is_quit_key('w' | kNumLock));
  // Qt: Escape is 0x01000000; F1 (0x01000030) and F2 are not '0' and '1',
  // Shift alone (0x01000020) is not the space bar.
  EXPECT_TRUE(is_quit_key(0x01000000));
  EXPECT_FALSE(desktop_key_name(0x01000030).has_value());
  EXPECT_FALSE(desktop_key_name(0x01000031).has_value());
  EXPECT_FALSE(desktop_key_name(0x01000020).has_value());
  EXPECT_FALSE(is_quit_key(0x01000051));  // Qt's F34, not 'Q'
  // No key within the wait is -1: not GTK's Delete (0xffff).
  EXPECT_FALSE(desktop_key_name(-1).has_value());
}

TEST(ArDesktopKeys, TheInteractionDocsExampleTurnsPointModeOnThroughTheSession) {
  // docs/interaction.md: from home, 12 x left, 5 x down, 2 x page up put the
  // tip on the Point button; space turns point mode on.
  Fixture fx;
  RigTracker tracker(fx.rig, fx.cam);
  Construction c;
  Recorded rec;
  ArSession session(tracker, c, rec.sink());
  double t = 0;
  auto key = [&](int code, bool down = true) {
    const auto name = desktop_key_name(code);
    ASSERT_TRUE(name.has_value());
    session.process_key({t += 0.05, 0, *name, down});
  };
  for (int i = 0; i < 12; ++i) key(0xff51);
  for (int i = 0; i < 5; ++i) key(0xff54);
  for (int i = 0; i < 2; ++i) key(0xff55);
  key(' ', true);
  key(' ', false);
  EXPECT_TRUE(session.layer().view(0).point_mode);
  EXPECT_FALSE(rec.samples("pen0").empty());
  bool mode_event = false;
  for (const auto& e : rec.events("mode")) mode_event = mode_event || e.data["point_mode"] == true;
  EXPECT_TRUE(mode_event);
}

}  // namespace
}  // namespace c3d::ar
