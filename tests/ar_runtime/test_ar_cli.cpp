// c3d-ar on the command line: calibrate from image files, run on an image
// folder into a journal (deterministic without latency records, which are
// the only difference otherwise), errors and usage exit codes, and the
// window path under Xvfb.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "ar_tool_support.h"
#include "c3d/ar_runtime/ar_records.h"
#include "c3d/ar_runtime/calibration.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/sim/synth/synthesize.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;
const std::string kTool = test::kArTool;

using test::ToolRun;
ToolRun run(const std::string& args) { return test::run_tool(args); }

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("c3d_ar_cli_" + std::to_string(getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// Ten frames of the example rig with the pen moving, as PNG files.
void write_frames(const std::string& dir) {
  fs::create_directories(dir);
  const Rig rig = test::example_rig();
  const TagScene scene(rig);
  const CameraModel cam = CameraModel::pinhole(640, 480, 554.25625842204079, 554.25625842204079, 319.5, 239.5);
  for (int i = 0; i < 10; ++i) {
    const std::map<std::string, Eigen::Isometry3d> devices{{"pen0", test::pose({-0.12 + 0.005 * i, 0.05, 0.06}, 25)},
                                                           {"pip0", test::pose({0.1, -0.14, 0.03}, -15)}};
    char name[32];
    std::snprintf(name, sizeof name, "/f%03d.png", i);
    cv::imwrite(dir + name, test::paint_rig(scene, cam, camera_looking_at({0.0, -0.38, 0.33}, {0.0, -0.03, 0}), devices));
  }
}

std::string exported(const std::string& journal, bool drop_latency) {
  const auto reader = journal::open_journal_reader(journal);
  std::ostringstream out;
  out << journal::session_header_line(reader->header()) << "\n";
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    const auto* e = std::get_if<journal::EventRecord>(&r);
    if (!(drop_latency && e && e->key == kLatencyRecordKey)) out << journal::session_record_line(r) << "\n";
    return true;
  });
  return out.str();
}

TEST(ArCli, CalibrateWritesACameraFileFromImageFiles) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  const CameraModel truth = CameraModel::pinhole(640, 480, 560, 560, 320, 240);
  const ChessboardSpec spec;
  const cv::Mat tex = chessboard_texture(spec, 20);
  const double w = 0.025 * 12, h = 0.025 * 9;
  const TexturedQuad board{tex, {Vec3(-w / 2, h / 2, 0), Vec3(w / 2, h / 2, 0), Vec3(w / 2, -h / 2, 0), Vec3(-w / 2, -h / 2, 0)}};
  const std::vector<Vec3> eyes{{0, -0.05, 0.45}, {0.2, -0.2, 0.35}, {-0.2, -0.15, 0.35}, {0.05, 0.25, 0.35}, {-0.25, 0.1, 0.3}};
  std::string files;
  for (std::size_t i = 0; i < eyes.size(); ++i) {
    PaintOptions o;
    o.gray = true;
    const std::string f = dir / ("board" + std::to_string(i) + ".png");
    cv::imwrite(f, paint_quads(truth, camera_looking_at(eyes[i], {0, 0, 0}, Vec3::UnitY()).inverse(), {board}, o));
    files += " " + f;
  }
  std::ofstream(dir / "blank.png");  // not an image: an error naming it
  EXPECT_EQ(run(kTool + " calibrate" + files + " " + (dir / "blank.png") + " -o " + (dir / "cam.yml")).code, 1);
  const ToolRun r = run(kTool + " calibrate" + files + " -o " + (dir / "cam.yml"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("avg_reprojection_error"), std::string::npos) << r.out;
  const CameraModel c = read_camera_file(dir / "cam.yml");
  EXPECT_NEAR(c.fx, 560, 5);
  EXPECT_NEAR(c.cy, 240, 3);
  // A board size that is not COLSxROWS is an error saying so (it was a bare "stoi").
  for (const char* bad : {"nine", "9x", "9x6x", "9*6"}) {
    const ToolRun b = run(kTool + " calibrate" + files + " --board " + bad + " -o " + (dir / "x.yml"));
    EXPECT_EQ(b.code, 1) << bad;
    EXPECT_NE(b.out.find(std::string("--board ") + bad + ": must be COLSxROWS"), std::string::npos) << b.out;
  }
}

TEST(ArCli, RunOnAnImageFolderJournalsDeterministically) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  write_frames(dir / "frames");
  const std::string rig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  const std::string base = kTool + " run --images " + (dir / "frames") + " --calib " + cam + " --rig " + rig;
  const ToolRun a = run(base + " --record " + (dir / "a.sqlite") + " --no-latency --out " + (dir / "overlay"));
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("frames 10 (board tracked in 10)"), std::string::npos) << a.out;
  EXPECT_TRUE(fs::exists(dir / "overlay/frame_000009.png"));
  ASSERT_EQ(run(base + " --record " + (dir / "b.sqlite") + " --no-latency").code, 0);
  ASSERT_EQ(run(base + " --record " + (dir / "c.sqlite")).code, 0);
  const std::string ea = exported(dir / "a.sqlite", false);
  EXPECT_EQ(ea, exported(dir / "b.sqlite", false));
  // With latency records: the same once they are dropped, and they are there.
  EXPECT_EQ(ea, exported(dir / "c.sqlite", true));
  EXPECT_NE(exported(dir / "c.sqlite", false).find("\"ar_latency\""), std::string::npos);
  EXPECT_NE(ea.find("\"ar_frame\""), std::string::npos);
  EXPECT_NE(ea.find("\"device\":\"pen0\""), std::string::npos);
  // A journal is never overwritten.
  EXPECT_EQ(run(base + " --record " + (dir / "a.sqlite")).code, 1);
}

TEST(ArCli, CameraFramesSavedBesideTheJournalRunAgainAsAVideo) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  write_frames(dir / "frames");
  const std::string rig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  const ToolRun a = run(kTool + " run --images " + (dir / "frames") + " --calib " + cam + " --rig " + rig +
                        " --record " + (dir / "a.sqlite") + " --save-camera " + (dir / "camera.avi"));
  ASSERT_EQ(a.code, 0) << a.out;
  const ToolRun b = run(kTool + " run --video " + (dir / "camera.avi") + " --calib " + cam + " --rig " + rig +
                        " --video-out " + (dir / "overlay.avi"));
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_NE(b.out.find("frames 10 (board tracked in 10)"), std::string::npos) << b.out;
  EXPECT_GT(fs::file_size(dir / "overlay.avi"), 1000u);
}

TEST(ArCli, SynthVideoOfASynthesizedSessionIsTrackedByRun) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  std::istringstream text(R"({"op": "point", "id": "A", "at": [0.0, 0.02, 0.08]})");
  sim::synth::SynthOptions so;
  so.rate = 30;
  sim::synth::synthesize_to_file(sim::synth::parse_script(text, "one_point"), so, dir / "s.sqlite");
  const std::string rig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json";
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/synthetic_1280x720.yml";
  const ToolRun v = run(kTool + " synth-video " + (dir / "s.sqlite") + " --rig " + rig + " --calib " + cam + " -o " +
                        (dir / "video") + " --fps 5 --painter");
  ASSERT_EQ(v.code, 0) << v.out;
  const ToolRun r = run(kTool + " run --images " + (dir / "video") + " --fps 5 --static-camera --calib " + cam +
                        " --rig " + rig);
  ASSERT_EQ(r.code, 0) << r.out;
  // Every frame shows the board.
  const auto frames = r.out.substr(r.out.find("frames ") + 7);
  const int n = std::stoi(frames);
  EXPECT_GT(n, 10);
  EXPECT_NE(r.out.find("(board tracked in " + std::to_string(n) + ")"), std::string::npos) << r.out;
}

TEST(ArCli, ErrorsNameTheProblemAndUsageErrorsExit2) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  std::ofstream(dir / "rig.json") << R"({"world": {"tags": [{"id": 0, "size": -1, "center": [0, 0, 0]}]}})";
  write_frames(dir / "frames");
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  const ToolRun bad = run(kTool + " run --images " + (dir / "frames") + " --calib " + cam + " --rig " + (dir / "rig.json"));
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("rig.json"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("size"), std::string::npos) << bad.out;
  EXPECT_EQ(run(kTool + " run --calib " + cam).code, 2);
  EXPECT_EQ(run(kTool + " run --camera 0 --video x.avi").code, 2);
  EXPECT_EQ(run(kTool + " run --video " + (dir / "none.avi") + " --calib " + cam + " --rig " + (dir / "rig.json")).code, 1);
}

TEST(ArCli, WindowPathUnderXvfb) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  if (!test::has_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  write_frames(dir / "frames");
  const std::string rig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json";
  const std::string cam = std::string(C3D_SOURCE_DIR) + "/recordings/ar/webcam_640x480_uncalibrated.yml";
  const ToolRun r = run(test::under_xvfb(kTool) + " run --images " + (dir / "frames") + " --calib " + cam + " --rig " + rig +
                    " --show --max-frames 4");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames 4"), std::string::npos) << r.out;
}

TEST(ArCli, DesktopModeOpensItsWindowUnderXvfbAndNeedsShow) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  if (!test::has_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  const ToolRun no_window = run(kTool + " run --desktop");
  EXPECT_EQ(no_window.code, 1);
  EXPECT_NE(no_window.out.find("--show"), std::string::npos) << no_window.out;
  const ToolRun r = run(test::under_xvfb(kTool) + " run --desktop --show --max-frames 3 --record " + (dir / "d.sqlite"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames 3"), std::string::npos) << r.out;
  const auto reader = journal::open_journal_reader(dir / "d.sqlite");
  EXPECT_EQ(reader->header().fields["desktop"], true);
}

}  // namespace
}  // namespace c3d::ar
