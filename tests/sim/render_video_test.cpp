// Videos a browser plays: `c3d-sim replay --video` writes H.264 (avc1) in an
// MP4 container, and Debian's headless Chromium loads it in a <video>, finds
// the duration of its frames and plays it; an odd frame size, which H.264
// cannot take, falls back to mp4v with a warning.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "c3d/sim/render/frame_schedule.h"

namespace c3d::sim::render {
namespace {

namespace fs = std::filesystem;

const std::string kElementary = std::string(C3D_SOURCE_DIR) + "/recordings/sessions/elementary_session.jsonl";

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::path(C3D_BINARY_DIR) / "render_test_out" / ("video-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ProcessRun {
  int code = -1;
  std::string out;
};

ProcessRun run(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, bytes_of(log)};
}

/// Renders the elementary session from 0 to 2 s at 10 frames per second.
ProcessRun render_video(const fs::path& dir, const std::string& size) {
  return run(std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + C3D_SIM_BINARY + " replay " + kElementary + " -o " +
                 dir.string() + " --from 0 --to 2 --fps 10 --size " + size + " --video " + (dir / "v.mp4").string() +
                 " -q",
             dir / "sim.log");
}

TEST(RenderVideo, TheVideoIsH264InAnMp4) {
  const fs::path dir = fresh_dir("h264");
  const ProcessRun r = render_video(dir, "320x240");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  const std::string bytes = bytes_of(dir / "v.mp4");
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  EXPECT_NE(bytes.find("avc1"), std::string::npos);  // the H.264 sample entry
  EXPECT_NE(bytes.find("avcC"), std::string::npos);  // and its decoder configuration
  fs::remove_all(dir);
}

TEST(RenderVideo, AnOddSizeFallsBackToMp4vWithAWarning) {
  const fs::path dir = fresh_dir("odd");
  const ProcessRun r = render_video(dir, "161x97");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: " + (dir / "v.mp4").string() + ": the video is MPEG-4 part 2 (mp4v)"), std::string::npos)
      << r.out;
  EXPECT_NE(bytes_of(dir / "v.mp4").find("mp4v"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RenderVideo, HeadlessChromiumLoadsAndPlaysIt) {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const fs::path dir = fresh_dir("chromium");
  ASSERT_EQ(render_video(dir, "320x240").code, 0);
  FrameSchedule schedule;
  schedule.fps = 10;
  schedule.from = 0;
  schedule.to = 2;
  const double duration = static_cast<double>(schedule.frame_count()) / schedule.fps;
  // The page writes what the <video> did into the DOM that --dump-dom prints:
  // its duration once the metadata loaded, and "played" once playback began
  // ("playing": the first frames decoded) or its clock moved; or the media error.
  const std::string page =
      "<!DOCTYPE html><html><body><video id=\"v\" src=\"v.mp4\" muted playsinline></video><div id=\"probe\"></div>"
      "<script>var v=document.getElementById('v'),p=document.getElementById('probe'),s={};"
      "function show(){p.textContent='duration '+(s.d===undefined?'none':s.d)+' played '+(s.played?'yes':'no')+"
      "' error '+(v.error?v.error.code:0);}"
      "v.addEventListener('loadedmetadata',function(){s.d=v.duration;show();v.play();});"
      "v.addEventListener('playing',function(){s.played=true;show();});"
      "v.addEventListener('timeupdate',function(){if(v.currentTime>0){s.played=true;show();}});"
      "v.addEventListener('error',show);show();</script></body></html>";
  std::ofstream(dir / "video.html") << page;
  const ProcessRun dom = run("timeout 120 chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files "
                      "--autoplay-policy=no-user-gesture-required --virtual-time-budget=20000 --dump-dom 'file://" +
                          (dir / "video.html").string() + "' 2>/dev/null",
                      dir / "dom.txt");
  ASSERT_EQ(dom.code, 0) << dom.out.substr(0, 2000);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom.out, m, std::regex("duration ([0-9.]+|none) played (yes|no) error ([0-9]+)")))
      << dom.out.substr(0, 2000);
  EXPECT_EQ(m[3], "0") << "media error";
  ASSERT_NE(m[1], "none") << "the video's metadata did not load";
  EXPECT_NEAR(std::stod(m[1]), duration, 0.15);
  EXPECT_EQ(m[2], "yes") << "the video did not play";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace c3d::sim::render
