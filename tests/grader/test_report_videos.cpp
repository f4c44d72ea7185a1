// The session videos of the report's student pages: the observer's view of
// the whole session, at most the style's length (a longer session plays
// faster), on by default only when the class's videos together stay within the
// budget, forced on or off; headless Chromium loads the embedded <video> and
// finds its duration.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "c3d/core/journal/journal_open.h"
#include "c3d/grader/batch.h"
#include "c3d/grader/html_report.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

namespace fs = std::filesystem;

const std::string kHelixSession =
    std::string(C3D_SOURCE_DIR) + "/recordings/sessions/synth/curvature_circle_helix.sqlite";

struct Graded {
  PreparedExercise prep;
  std::vector<SessionResult> results;
  std::vector<std::shared_ptr<Construction>> finals;
};

Graded grade_helix_session() {
  Graded g;
  g.prep = prepare_exercise(load_exercise((test::exercises_dir() / "curvature" / "exercise.json").string()));
  g.results = grade_batch(g.prep, {kHelixSession}, {}, &g.finals);
  return g;
}

/// The <video> of a student's page (its src), or "" when there is none.
std::string video_src(const fs::path& page) {
  std::smatch m;
  const std::string html = test::read_text(page);
  return std::regex_search(html, m, std::regex("<video src=\"([^\"]+)\"")) ? m[1].str() : "";
}

/// The duration the video of `length` session seconds has: its frames at the
/// style's rate over its fps.
double expected_seconds(double length, const VideoStyle& s) {
  const double rate = std::max(1.0, length / s.max_seconds);
  return (std::floor(length * s.fps / rate + 1e-9) + 1) / s.fps;
}

double session_length(const std::string& path) {
  const auto reader = journal::open_journal_reader(path);
  double first = 0, last = 0;
  bool any = false;
  reader->for_each(0, [&](std::size_t, const journal::Record& r) {
    const double t = journal::time_of(r);
    if (!any) first = t;
    last = t;
    any = true;
    return true;
  });
  return last - std::min(0.0, first);
}

TEST(ReportVideos, AutoRendersThemOnlyWithinTheBudgetAndOnAndOffForceIt) {
  const Graded g = grade_helix_session();
  test::TempDir dir("ReportVideos");
  ReportOptions o;
  o.picture_width = 64;
  o.picture_height = 48;
  o.video_style.max_seconds = 2;
  o.video_budget_pixels = 0;  // nothing is cheap
  write_html_report(dir.file("auto-over"), g.prep, g.results, g.finals, o);
  const std::string page = page_name(g.results[0].student, 0) + ".html";
  EXPECT_EQ(video_src(dir.path() / "auto-over" / page), "");
  o.video_budget_pixels = 1e9;
  write_html_report(dir.file("auto-within"), g.prep, g.results, g.finals, o);
  const std::string src = video_src(dir.path() / "auto-within" / page);
  ASSERT_FALSE(src.empty());
  EXPECT_GT(fs::file_size(dir.path() / "auto-within" / src), 1000u);
  EXPECT_EQ(test::read_text(dir.path() / "auto-within" / src).substr(4, 4), "ftyp");  // an MP4 container
  o.videos = ReportOptions::Videos::Off;
  write_html_report(dir.file("off"), g.prep, g.results, g.finals, o);
  EXPECT_EQ(video_src(dir.path() / "off" / page), "");
  o.videos = ReportOptions::Videos::On;
  o.pictures = false;
  o.video_budget_pixels = 0;
  write_html_report(dir.file("on"), g.prep, g.results, g.finals, o);
  EXPECT_NE(video_src(dir.path() / "on" / page), "");
  // Auto without pictures renders nothing.
  o.videos = ReportOptions::Videos::Auto;
  o.video_budget_pixels = 1e9;
  write_html_report(dir.file("auto-no-pictures"), g.prep, g.results, g.finals, o);
  EXPECT_EQ(video_src(dir.path() / "auto-no-pictures" / page), "");
}

TEST(ReportVideos, ChromiumLoadsTheEmbeddedVideoWithItsDuration) {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const Graded g = grade_helix_session();
  test::TempDir dir("ReportVideosChromium");
  ReportOptions o;
  o.pictures = false;
  o.videos = ReportOptions::Videos::On;
  o.video_style.max_seconds = 4;
  write_html_report(dir.file("report"), g.prep, g.results, g.finals, o);
  const fs::path page = dir.path() / "report" / (page_name(g.results[0].student, 0) + ".html");
  ASSERT_NE(video_src(page), "");
  const double length = session_length(kHelixSession);
  ASSERT_GT(length, o.video_style.max_seconds);  // so the video plays faster than the session
  // The page's own <video>, probed: its duration once its metadata loaded, or its media error.
  const std::string probe =
      "<div id=\"probe\"></div><script>var v=document.querySelector('video'),p=document.getElementById('probe');"
      "function show(){p.textContent='duration '+(v.readyState>0?v.duration:'none')+' error '+"
      "(v.error?v.error.code:0);}"
      "v.addEventListener('loadedmetadata',show);v.addEventListener('error',show);show();</script>";
  const auto dom = test::chromium_dom_with_probe(page, probe, 20000);
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom.out, m, std::regex("duration ([0-9.]+|none) error ([0-9]+)")))
      << dom.out.substr(0, 2000);
  EXPECT_EQ(m[2], "0") << "media error";
  ASSERT_NE(m[1], "none") << "the video's metadata did not load";
  EXPECT_NEAR(std::stod(m[1]), expected_seconds(length, o.video_style), 0.15);
}

}  // namespace
}  // namespace c3d::grader
