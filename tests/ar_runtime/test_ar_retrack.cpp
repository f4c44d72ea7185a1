// c3d-ar retrack: an old session's ar_frame detections run again through the
// tracker. The same rig gives the same records and hash (and a journal that
// c3d replay --verify accepts); a rig with the pen's tip 1 cm further out
// moves the clicked point by 1 cm; re-tracking a re-track gives the same
// records; the window's pen button is carried over from the old pen0
// samples; bad journals and usage are errors with their exit codes.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/retrack.h"
#include "c3d/ar_runtime/tracker_settings.h"
#include "c3d/ar_runtime/window_button_recovery.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/journal_recorder.h"
#include "c3d/core/journal/recording_provenance.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;
const std::string kTool = std::string(C3D_BINARY_DIR) + "/bin/c3d-ar";
const std::string kRig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
const std::string kCam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";

struct ToolRun {
  int code;
  std::string out;
};

ToolRun run(const std::string& args) {
  FILE* p = popen((args + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("c3d_ar_retrack_" + std::to_string(getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// Header line and records of a journal as JSON Lines (ar_latency dropped on request).
struct Exported {
  nlohmann::ordered_json header;
  std::string records;
  std::vector<journal::CommandRecord> commands;
};

Exported exported(const std::string& path, bool drop_latency = false) {
  const auto reader = journal::open_journal_reader(path);
  Exported e;
  e.header = reader->header().fields;
  std::ostringstream out;
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    const auto* ev = std::get_if<journal::EventRecord>(&r);
    if (drop_latency && ev && ev->key == kLatencyRecordKey) return true;
    if (const auto* c = std::get_if<journal::CommandRecord>(&r)) e.commands.push_back(*c);
    out << journal::session_record_line(r) << "\n";
    return true;
  });
  e.records = out.str();
  return e;
}

Vec3 point_at(const journal::CommandRecord& c) {
  const auto& at = c.command["at"];
  return {at[0].get<double>(), at[1].get<double>(), at[2].get<double>()};
}

/// The session of test_ar_session's button-marker test as painted frames:
/// the pen presses the PIP's Point button, then clicks a point in space.
struct Script {
  Rig rig = test::example_rig();
  TagScene scene{rig};
  CameraModel cam = CameraModel::pinhole(640, 480, 554.25625842204079, 554.25625842204079, 319.5, 239.5);
  Eigen::Isometry3d world_from_camera = camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0});
  Eigen::Isometry3d pip = test::pose({0.1, -0.14, 0.03}, -15);
  Eigen::Isometry3d in_space = test::pose({0.0, 0.12, 0.05});
  struct Step {
    Eigen::Isometry3d pen;
    bool pressed;
    int frames;
  };
  std::vector<Step> steps;
  Script() {
    Construction c;
    interaction::InteractionLayer probe(c);
    Vec2 button = Vec2::Zero();
    for (const auto& w : probe.widgets(0))
      if (w.name == "sys:point") button = w.rect.center();
    // 5 mm short of the button's centre along the pen: with the tip 1 cm further
    // out it is 5 mm past the centre, on the button too.
    Eigen::Isometry3d at_button = pip;
    at_button.translation() = pip * Vec3(button.x() - 0.005, button.y(), 0.01);
    steps = {{at_button, false, 8}, {at_button, true, 3}, {at_button, false, 3},
             {in_space, false, 8},  {in_space, true, 3},  {in_space, false, 3}};
  }
  cv::Mat frame(const Step& s) const {
    return test::paint_rig(scene, cam, world_from_camera, {{"pen0", s.pen}, {"pip0", pip}},
                           s.pressed ? std::set<std::string>{"pen0"} : std::set<std::string>{});
  }
  void write_frames(const std::string& dir) const {
    fs::create_directories(dir);
    int i = 0;
    for (const auto& s : steps) {
      const cv::Mat image = frame(s);
      for (int k = 0; k < s.frames; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/f%03d.png", i++);
        cv::imwrite(dir + name, image);
      }
    }
  }
};

/// A session made by `c3d-ar run` on the script's frames (with latency records).
std::string recorded_session(const TempDir& dir) {
  Script().write_frames(dir / "frames");
  const ToolRun r = run(kTool + " run --images " + (dir / "frames") + " --calib " + kCam + " --rig " + kRig +
                        " --record " + (dir / "old.sqlite"));
  EXPECT_EQ(r.code, 0) << r.out;
  return dir / "old.sqlite";
}

std::string line_after(const std::string& out, const std::string& prefix) {
  const auto p = out.find(prefix);
  if (p == std::string::npos) return "";
  return out.substr(p + prefix.size(), out.find('\n', p) - p - prefix.size());
}

TEST(ArRetrack, TheSameRigGivesTheSameRecordsAndHashAndReplayVerifies) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const std::string old = recorded_session(dir);
  const Exported a = exported(old, true);
  ASSERT_EQ(a.commands.size(), 1u) << a.records.substr(0, 2000);
  EXPECT_EQ(a.commands[0].command["op"], "point");
  const ToolRun r = run(kTool + " retrack " + old + " -o " + (dir / "new.sqlite"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames 28 (board tracked in 28)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("commands 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("latency not measured"), std::string::npos) << r.out;
  EXPECT_EQ(line_after(r.out, "hash "), *a.commands.back().hash);
  const Exported b = exported(dir / "new.sqlite");
  // Every record the same (the old ar_latency records aside: nothing was timed).
  EXPECT_EQ(b.records, a.records);
  EXPECT_EQ(b.records.find("\"ar_latency\""), std::string::npos);
  EXPECT_NE(b.records.find("\"ar_frame\""), std::string::npos);
  EXPECT_EQ(b.header["retrack"]["from"], old);
  EXPECT_EQ(b.header["retrack"]["from_final_hash"], *a.commands.back().hash);
  EXPECT_EQ(b.header["program"], "c3d-ar");
  EXPECT_EQ(b.header["rig"], a.header["rig"]);
  EXPECT_EQ(b.header["camera"], a.header["camera"]);
  EXPECT_EQ(b.header["source"], a.header["source"]);
  const ToolRun v = run(std::string(C3D_BINARY) + " replay --verify " + (dir / "new.sqlite"));
  EXPECT_EQ(v.code, 0) << v.out;
}

TEST(ArRetrack, ARigWithThePenTipOneCentimetreFurtherOutMovesTheClickedPointByIt) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const std::string old = recorded_session(dir);
  // The pen's tags (and its button marker) 1 cm further behind the tip.
  auto j = nlohmann::ordered_json::parse(std::ifstream(kRig));
  j["devices"]["pen0"]["tags"][0]["center"][0] = -0.08;
  j["devices"]["pen0"]["button"]["center"][0] = -0.135;
  std::ofstream(dir / "longer_pen.json") << j.dump(2);
  const ToolRun r = run(kTool + " retrack " + old + " -o " + (dir / "new.sqlite") + " --rig " + (dir / "longer_pen.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  const Exported a = exported(old), b = exported(dir / "new.sqlite");
  ASSERT_EQ(a.commands.size(), 1u);
  ASSERT_EQ(b.commands.size(), 1u);
  EXPECT_EQ(b.commands[0].command["op"], "point");
  // The pen held level along world +x when it clicked: the point moves 1 cm along x.
  const Vec3 moved = point_at(b.commands[0]) - point_at(a.commands[0]);
  std::printf("clicked point moved by (%.3f, %.3f, %.3f) mm\n", 1000 * moved.x(), 1000 * moved.y(), 1000 * moved.z());
  EXPECT_NEAR(moved.x(), 0.01, 0.001);
  EXPECT_NEAR(moved.y(), 0.0, 0.001);
  EXPECT_NEAR(moved.z(), 0.0, 0.001);
  EXPECT_EQ(b.header["rig"]["devices"]["pen0"]["tags"][0]["center"][0], -0.08);
  EXPECT_EQ(b.header["retrack"]["from_final_hash"], *a.commands.back().hash);
}

TEST(ArRetrack, WithTheClassKeyTheReTrackIsSignedAndOnlyASessionSignedWithItIsReSigned) {
  TempDir dir;
  const std::string key = dir / "class.key", other = dir / "other.key";
  std::ofstream(key) << "5d41402abc4b2a76b9719d911017c592aaf8d1e2b1a0c3d4e5f60718293a4b5c\n";
  std::ofstream(other) << "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff\n";
  Script().write_frames(dir / "frames");
  auto record = [&](const std::string& name, const std::string& extra) {
    const ToolRun r = run(kTool + " run --images " + (dir / "frames") + " --calib " + kCam + " --rig " + kRig +
                          " --place room-7 --start-time 2026-12-18T10:00:00Z --record " + (dir / name) + extra);
    EXPECT_EQ(r.code, 0) << r.out;
    return dir / name;
  };
  const std::string old = record("old.sqlite", " --key-file " + key);
  const ToolRun r = run(kTool + " retrack " + old + " -o " + (dir / "new.sqlite") + " --key-file " + key);
  ASSERT_EQ(r.code, 0) << r.out;
  const journal::SqliteJournalReader reader(dir / "new.sqlite");
  EXPECT_EQ(reader.digest_algorithm(), "hmac-sha-256");
  const auto provenance = journal::RecordingProvenance::from_header(reader.header());
  ASSERT_TRUE(provenance);
  EXPECT_EQ(provenance->recorder, journal::recorder_name("c3d-ar retrack"));
  EXPECT_EQ(provenance->place, "room-7");  // where and when the session was made
  EXPECT_EQ(provenance->start_time, "2026-12-18T10:00:00Z");
  EXPECT_EQ(run(std::string(C3D_BINARY) + " journal verify " + (dir / "new.sqlite") + " --key-file " + key).code, 0);
  EXPECT_NE(run(std::string(C3D_BINARY) + " journal verify " + (dir / "new.sqlite") + " --key-file " + other).code, 0);
  // Signed or not, the re-track's records are the same.
  ASSERT_EQ(run(kTool + " retrack " + old + " -o " + (dir / "plain.sqlite")).code, 0);
  EXPECT_EQ(exported(dir / "new.sqlite").records, exported(dir / "plain.sqlite").records);
  EXPECT_EQ(journal::SqliteJournalReader(dir / "plain.sqlite").digest_algorithm(), "sha-256");

  // An unsigned session, or one signed with another key, is not re-signed.
  const std::string unsigned_old = record("unsigned.sqlite", "");
  const ToolRun refused = run(kTool + " retrack " + unsigned_old + " -o " + (dir / "x.sqlite") + " --key-file " + key);
  EXPECT_EQ(refused.code, 1) << refused.out;
  EXPECT_NE(refused.out.find("unsigned.sqlite: not signed"), std::string::npos) << refused.out;
  const std::string foreign = record("foreign.sqlite", " --key-file " + other);
  const ToolRun wrong = run(kTool + " retrack " + foreign + " -o " + (dir / "x.sqlite") + " --key-file " + key);
  EXPECT_EQ(wrong.code, 1) << wrong.out;
  EXPECT_NE(wrong.out.find("foreign.sqlite: does not verify under the class key"), std::string::npos) << wrong.out;
  // A missing key file is an error, never a new key.
  const ToolRun missing = run(kTool + " retrack " + old + " -o " + (dir / "x.sqlite") + " --key-file " + (dir / "no.key"));
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.out.find("no.key"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(dir / "no.key"));
  EXPECT_FALSE(fs::exists(dir / "x.sqlite"));
}

TEST(ArRetrack, ReTrackingAReTrackGivesTheSameRecords) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const std::string old = recorded_session(dir);
  ASSERT_EQ(run(kTool + " retrack " + old + " -o " + (dir / "b.sqlite") + " --static-camera").code, 0);
  ASSERT_EQ(run(kTool + " retrack " + (dir / "b.sqlite") + " -o " + (dir / "c.sqlite") + " --static-camera").code, 0);
  ASSERT_EQ(run(kTool + " retrack " + old + " -o " + (dir / "b2.sqlite") + " --static-camera").code, 0);
  const Exported b = exported(dir / "b.sqlite"), c = exported(dir / "c.sqlite"), b2 = exported(dir / "b2.sqlite");
  EXPECT_EQ(c.records, b.records);
  EXPECT_EQ(b2.records, b.records);
  EXPECT_EQ(c.header["retrack"]["from"], dir / "b.sqlite");
  EXPECT_EQ(c.header["retrack"]["static_camera"], true);
  // c says it came from b, with b's final hash; otherwise the headers are the same.
  ASSERT_FALSE(b.commands.empty());
  EXPECT_EQ(c.header["retrack"]["from_final_hash"], *b.commands.back().hash);
  auto hb = b.header, hc = c.header, hb2 = b2.header;
  for (auto* h : {&hb, &hc, &hb2}) {
    (*h)["retrack"].erase("from");
    (*h)["retrack"].erase("from_final_hash");
  }
  EXPECT_EQ(hb.dump(), hc.dump());
  EXPECT_EQ(hb.dump(), hb2.dump());
  EXPECT_EQ(b2.header["retrack"]["from_final_hash"], b.header["retrack"]["from_final_hash"]);
}

TEST(ArRetrack, ATableCameraSessionIsReTrackedAsOneWithoutBeingToldAgain) {
  // The run's header records its tracker settings; a re-track uses them
  // unless a flag says otherwise.
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  Script().write_frames(dir / "frames");
  ASSERT_EQ(run(kTool + " run --images " + (dir / "frames") + " --calib " + kCam + " --rig " + kRig +
                " --static-camera --no-filter --record " + (dir / "old.sqlite"))
                .code,
            0);
  const Exported a = exported(dir / "old.sqlite", true);
  EXPECT_EQ(a.header["tracker"]["static_camera"], true);
  EXPECT_EQ(a.header["tracker"]["filter"], false);
  EXPECT_EQ(a.header["tracker"]["detector"]["family"], "tag36h11");
  ASSERT_EQ(run(kTool + " retrack " + (dir / "old.sqlite") + " -o " + (dir / "as_recorded.sqlite")).code, 0);
  const Exported same = exported(dir / "as_recorded.sqlite");
  EXPECT_EQ(same.records, a.records);
  EXPECT_EQ(same.header["tracker"], a.header["tracker"]);
  EXPECT_EQ(same.header["retrack"]["static_camera"], true);
  EXPECT_EQ(same.header["retrack"]["filter"], false);
  // Told otherwise: a moving, filtered camera tracks the same detections differently.
  ASSERT_EQ(run(kTool + " retrack " + (dir / "old.sqlite") + " -o " + (dir / "moving.sqlite") +
                " --moving-camera --filter")
                .code,
            0);
  const Exported moving = exported(dir / "moving.sqlite");
  EXPECT_EQ(moving.header["tracker"]["static_camera"], false);
  EXPECT_EQ(moving.header["tracker"]["filter"], true);
  EXPECT_NE(moving.records, a.records);
  // Contradicting flags are a usage error.
  EXPECT_EQ(run(kTool + " retrack " + (dir / "old.sqlite") + " -o " + (dir / "x.sqlite") +
                " --static-camera --moving-camera")
                .code,
            2);
  EXPECT_EQ(run(kTool + " retrack " + (dir / "old.sqlite") + " -o " + (dir / "x.sqlite") + " --filter --no-filter").code,
            2);
  EXPECT_FALSE(fs::exists(dir / "x.sqlite"));
}

TEST(ArRetrack, CurrentTrackerSettingsKeepOnlyTheRecordedSetup) {
  // The header's tracker: a table camera without filters, and an old
  // runtime's loss threshold and pose limit.
  journal::SessionHeader old = ar_session_header(test::example_rig(), test::test_camera(), "test");
  TrackerOptions was;
  was.static_camera = true;
  was.filter = false;
  was.lost_after_frames = 9;
  was.pose.max_rms_px = 4;
  old.fields["tracker"] = tracker_settings_to_json(was);
  RetrackOptions as_recorded;
  const TrackerOptions a = retrack_tracker_options(old, as_recorded, "old.sqlite");
  EXPECT_EQ(a.lost_after_frames, 9);
  EXPECT_EQ(a.pose.max_rms_px, 4);
  EXPECT_TRUE(a.static_camera);
  RetrackOptions current;
  current.current_settings = true;
  const TrackerOptions b = retrack_tracker_options(old, current, "old.sqlite");
  const TrackerOptions defaults;
  EXPECT_EQ(b.lost_after_frames, defaults.lost_after_frames);
  EXPECT_EQ(b.pose.max_rms_px, defaults.pose.max_rms_px);
  EXPECT_TRUE(b.static_camera);  // the setup stays
  EXPECT_FALSE(b.filter);
  current.filter = true;  // and a flag still wins
  EXPECT_TRUE(retrack_tracker_options(old, current, "old.sqlite").filter);
  // A header without settings: the defaults, but for the filter and the
  // search, which a runtime that did not record its settings did not have.
  const journal::SessionHeader older = ar_session_header(test::example_rig(), test::test_camera(), "test");
  TrackerOptions then = defaults;
  then.filter_model = FilterModel::OneEuro;
  then.search_missed = false;
  EXPECT_EQ(tracker_settings_to_json(retrack_tracker_options(older, as_recorded, "older.sqlite")).dump(),
            tracker_settings_to_json(then).dump());
  // Asked for today's tracker, it gets the motion model.
  EXPECT_EQ(retrack_tracker_options(older, current, "older.sqlite").filter_model, FilterModel::MotionModel);
}

/// A journal with an AR header and these records, written in-process.
void write_journal(const std::string& path, const journal::SessionHeader& header,
                   const std::vector<journal::Record>& records) {
  journal::Recorder rec(std::make_unique<journal::SqliteJournalWriter>(path), header);
  for (const auto& r : records) rec.record(r);
  rec.close();
}

TEST(ArRetrack, TheWindowButtonIsCarriedOverFromTheOldPenSamples) {
  // The old session pressed with the window's button (space / mouse), never
  // with the marker: its pen0 samples are the only trace of it.
  Script s;
  TagDetector detector;
  std::vector<std::vector<TagDetection>> frames;
  std::vector<bool> window;
  for (const auto& step : s.steps) {
    const auto ds = detector.detect(s.frame({step.pen, false, 1}));
    for (int k = 0; k < step.frames; ++k) {
      frames.push_back(ds);
      window.push_back(step.pressed);
    }
  }
  TempDir dir;
  {
    const TrackerOptions options;  // recorded in the header, as a run does
    journal::Recorder rec(std::make_unique<journal::SqliteJournalWriter>(dir / "old.sqlite"),
                          ar_session_header(s.rig, s.cam, "window test", &options));
    RigTracker tracker(s.rig, s.cam, options);
    Construction c;
    ArSession session(tracker, c, [&](const journal::Record& r) { rec.record(r); });
    for (std::size_t i = 0; i < frames.size(); ++i) {
      ButtonInput b;
      b.mouse = window[i];
      session.process_detections(frames[i], static_cast<int64_t>(i), i / 30.0, b);
    }
    rec.close();
  }
  Construction c;
  const RunSummary sum = retrack_journal(dir / "old.sqlite", dir / "new.sqlite", {}, c);
  const Exported a = exported(dir / "old.sqlite"), b = exported(dir / "new.sqlite");
  ASSERT_EQ(a.commands.size(), 1u);
  EXPECT_EQ(sum.commands, 1);
  EXPECT_EQ(sum.final_hash, *a.commands.back().hash);
  EXPECT_EQ(b.records, a.records);
  // Without the carried-over button nothing would be pressed: the marker never showed.
  Construction none;
  RigTracker tracker(s.rig, s.cam);
  ArSession plain(tracker, none);
  for (std::size_t i = 0; i < frames.size(); ++i) plain.process_detections(frames[i], static_cast<int64_t>(i), i / 30.0);
  EXPECT_EQ(plain.layer().command_count(), 0);
}

journal::EventRecord frame_of(std::vector<int> ids) {
  nlohmann::ordered_json d;
  d["frame"] = 0;
  d["tags"] = nlohmann::ordered_json::array();
  for (int id : ids) {
    TagDetection t;
    t.id = id;
    t.corners = {cv::Point2d(0, 0), cv::Point2d(1, 0), cv::Point2d(1, 1), cv::Point2d(0, 1)};
    d["tags"].push_back(t.to_json());
  }
  return {0, kFrameRecordKey, d};
}

journal::Sample pen(int64_t buttons) {
  journal::Sample s;
  s.device = "pen0";
  s.buttons = buttons;
  return s;
}

TEST(ArRetrack, WindowButtonRecoveryHoldsTheLastKnownStateWhereThePenSamplesDoNotShowIt) {
  WindowButtonRecovery w(test::example_rig());  // pen0's marker: tag 11, pressed while visible
  w.add(frame_of({0, 10}));
  w.add(pen(1));  // tracked, no marker: the window's button is down
  w.add(frame_of({0}));  // pen not tracked: unknown, held
  w.add(frame_of({0}));
  w.add(journal::EventRecord{0, kTrackingRecordKey, {{"device", "pen0"}, {"state", "lost"}}});
  w.add(pen(0));  // the release at the lost pose, not the window's state
  w.add(frame_of({0, 10, 11}));
  w.add(pen(1));  // the marker presses: the window's state is hidden behind it, held
  w.add(frame_of({0, 10}));
  w.add(pen(0));  // tracked, no marker: released
  w.add(frame_of({0, 10, 11}));
  w.add(pen(1));
  EXPECT_EQ(w.finish(), (std::vector<bool>{true, true, true, true, false, false}));
}

TEST(ArRetrack, TheNewHeadersDetectorIsTheOldOnesOrAbsent) {
  // A re-track detects nothing: its header names the detector that found the
  // tags, or none for a journal that did not record it.
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const std::string old = recorded_session(dir);
  ASSERT_EQ(run(kTool + " retrack " + old + " -o " + (dir / "b.sqlite")).code, 0);
  EXPECT_EQ(exported(dir / "b.sqlite").header["tracker"]["detector"], exported(old).header["tracker"]["detector"]);
  write_journal(dir / "bare.sqlite", ar_session_header(test::example_rig(), test::test_camera(), "test"),
                {frame_of({0})});
  ASSERT_EQ(run(kTool + " retrack " + (dir / "bare.sqlite") + " -o " + (dir / "c.sqlite")).code, 0);
  const auto c = exported(dir / "c.sqlite").header["tracker"];
  EXPECT_FALSE(c.contains("detector")) << c.dump();
  EXPECT_EQ(c["lost_after_frames"], TrackerOptions{}.lost_after_frames);
}

TEST(ArRetrack, BadJournalsAndOutputsAreErrorsNamingTheFileAndUsageExits2) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const ToolRun missing = run(kTool + " retrack " + (dir / "none.sqlite") + " -o " + (dir / "x.sqlite"));
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("none.sqlite"), std::string::npos) << missing.out;
  // Not written by c3d-ar.
  journal::SessionHeader other;
  other.fields["program"] = "c3d-sim";
  write_journal(dir / "sim.sqlite", other, {pen(0)});
  const ToolRun sim = run(kTool + " retrack " + (dir / "sim.sqlite") + " -o " + (dir / "x.sqlite"));
  EXPECT_EQ(sim.code, 1);
  EXPECT_NE(sim.out.find("sim.sqlite: not an AR journal"), std::string::npos) << sim.out;
  // An AR header, but no frames.
  const Rig rig = test::example_rig();
  const auto header = ar_session_header(rig, test::test_camera(), "test");
  write_journal(dir / "empty.sqlite", header, {pen(0)});
  const ToolRun empty = run(kTool + " retrack " + (dir / "empty.sqlite") + " -o " + (dir / "x.sqlite"));
  EXPECT_EQ(empty.code, 1);
  EXPECT_NE(empty.out.find("empty.sqlite: no ar_frame records"), std::string::npos) << empty.out;
  // A malformed ar_frame record: named by its index.
  auto bad = frame_of({0});
  bad.data["tags"][0]["corners"] = "none";
  write_journal(dir / "bad.sqlite", header, {frame_of({0}), pen(0), bad});
  const ToolRun malformed = run(kTool + " retrack " + (dir / "bad.sqlite") + " -o " + (dir / "x.sqlite"));
  EXPECT_EQ(malformed.code, 1);
  EXPECT_NE(malformed.out.find("bad.sqlite: record 2 (ar_frame"), std::string::npos) << malformed.out;
  EXPECT_NE(malformed.out.find("four corners"), std::string::npos) << malformed.out;
  EXPECT_FALSE(fs::exists(dir / "x.sqlite"));  // checked before anything is written
  // A malformed "tracker" in the header: named, and nothing written.
  auto bad_tracker = header;
  bad_tracker.fields["tracker"] = {{"position_filter", {{"min_cutoff", -1}}}};
  write_journal(dir / "bad_tracker.sqlite", bad_tracker, {frame_of({0})});
  const ToolRun settings = run(kTool + " retrack " + (dir / "bad_tracker.sqlite") + " -o " + (dir / "x.sqlite"));
  EXPECT_EQ(settings.code, 1);
  EXPECT_NE(settings.out.find("bad_tracker.sqlite header: tracker.position_filter.min_cutoff: must be more than 0"),
            std::string::npos)
      << settings.out;
  EXPECT_FALSE(fs::exists(dir / "x.sqlite"));
  // An existing output is never overwritten.
  write_journal(dir / "good.sqlite", header, {frame_of({0})});
  std::ofstream(dir / "taken.sqlite") << "mine";
  const ToolRun taken = run(kTool + " retrack " + (dir / "good.sqlite") + " -o " + (dir / "taken.sqlite"));
  EXPECT_EQ(taken.code, 1);
  EXPECT_NE(taken.out.find("taken.sqlite exists"), std::string::npos) << taken.out;
  EXPECT_EQ(std::ifstream(dir / "taken.sqlite").rdbuf() ? fs::file_size(dir / "taken.sqlite") : 0u, 4u);
  EXPECT_EQ(run(kTool + " retrack " + (dir / "good.sqlite") + " -o " + (dir / "ok.sqlite")).code, 0);
  // A rig of another family, a camera file for another image size: not these detections'.
  auto j = nlohmann::ordered_json::parse(std::ifstream(kRig));
  j["family"] = "tag25h9";
  std::ofstream(dir / "tag25h9.json") << j.dump();
  const ToolRun family = run(kTool + " retrack " + (dir / "good.sqlite") + " -o " + (dir / "f.sqlite") + " --rig " +
                             (dir / "tag25h9.json"));
  EXPECT_EQ(family.code, 1);
  EXPECT_NE(family.out.find("family tag25h9"), std::string::npos) << family.out;
  const std::string hd = std::string(C3D_SOURCE_DIR) + "/recordings/ar/synthetic_1280x720.yml";
  const ToolRun size = run(kTool + " retrack " + (dir / "good.sqlite") + " -o " + (dir / "s.sqlite") + " --calib " + hd);
  EXPECT_EQ(size.code, 1);
  EXPECT_NE(size.out.find("1280x720 images"), std::string::npos) << size.out;
  EXPECT_FALSE(fs::exists(dir / "f.sqlite"));
  EXPECT_FALSE(fs::exists(dir / "s.sqlite"));
  EXPECT_EQ(run(kTool + " retrack " + (dir / "good.sqlite")).code, 2);
  EXPECT_EQ(run(kTool + " retrack -o " + (dir / "y.sqlite")).code, 2);
  EXPECT_EQ(run(kTool + " retrack " + (dir / "good.sqlite") + " -o " + (dir / "z.sqlite") + " --frobnicate").code, 2);
}

}  // namespace
}  // namespace c3d::ar
