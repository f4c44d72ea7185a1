// The teachers' report: the class table, per-student pages with status, error
// and note, rendered pictures with the judged object highlighted and the SVG
// curvature plots; loaded in Debian's headless chromium, which must show the
// pages with every picture decoded.
#include <gtest/gtest.h>

#include <regex>

#include "c3d/grader/batch.h"
#include "c3d/grader/html_report.h"
#include "c3d/sim/render/image.h"
#include "grader_test_support.h"

namespace c3d::grader {
namespace {

namespace fs = std::filesystem;

class HtmlReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("HtmlReport");
    const auto ex = test::exercises_dir() / "curvature";
    prep_ = new PreparedExercise(prepare_exercise(load_exercise((ex / "exercise.json").string())));
    std::vector<std::shared_ptr<Construction>> finals;
    results_ = new std::vector<SessionResult>(grade_batch(*prep_, collect_sessions({(ex / "sessions").string()}), {}, &finals));
    write_html_report(dir_->file("report"), *prep_, *results_, finals);
  }
  static void TearDownTestSuite() {
    delete results_;
    delete prep_;
    delete dir_;
  }
  static fs::path report() { return dir_->path() / "report"; }
  static test::TempDir* dir_;
  static PreparedExercise* prep_;
  static std::vector<SessionResult>* results_;
};
test::TempDir* HtmlReport::dir_ = nullptr;
PreparedExercise* HtmlReport::prep_ = nullptr;
std::vector<SessionResult>* HtmlReport::results_ = nullptr;

TEST_F(HtmlReport, ClassTableHasEveryStudentWithScoreAndStatusPerTask) {
  const std::string html = test::read_text(report() / "index.html");
  EXPECT_NE(html.find("<a href=\"1-curvature-correct.html\">curvature-correct</a></td><td>15 / 15</td>"
                      "<td class=\"correct\">correct</td><td class=\"correct\">correct</td><td class=\"correct\">correct</td>"),
            std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"static\">static</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"missing\">missing</td>"), std::string::npos);
}

TEST_F(HtmlReport, StudentPageHasNotesPicturesAndCurvaturePlots) {
  const std::string html = test::read_text(report() / "5-curvature-wrong.html");
  EXPECT_NE(html.find("this is the rectifying plane at P, not the curvature (osculating) plane"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"5-curvature-wrong-task3.png\""), std::string::npos) << html;
  EXPECT_NE(html.find("S highlighted"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"5-curvature-wrong-task2-curvature.svg\""), std::string::npos);
  const auto png = sim::render::read_png((report() / "5-curvature-wrong-task3.png").string());
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 480);
  const std::string svg = test::read_text(report() / "5-curvature-wrong-task2-curvature.svg");
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("P: &#954; = "), std::string::npos);
  EXPECT_NE(svg.find("student: "), std::string::npos);  // the wrong circle's 1/r, dashed
}

TEST_F(HtmlReport, PicturesDifferWhenADifferentObjectIsHighlighted) {
  const auto a = sim::render::read_png((report() / "5-curvature-wrong-task1.png").string());
  const auto b = sim::render::read_png((report() / "5-curvature-wrong-task3.png").string());
  EXPECT_FALSE(a == b);
}

TEST_F(HtmlReport, ChromiumLoadsThePagesAndDecodesEveryPicture) {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  // A page script writes, once everything has loaded, how many images there
  // are and how many decoded (naturalWidth > 0) into the DOM that --dump-dom prints.
  const std::string probe =
      "<script>window.addEventListener('load',function(){var i=document.images,n=0;"
      "for(var k=0;k<i.length;k++)if(i[k].complete&&i[k].naturalWidth>0)n++;"
      "var d=document.createElement('div');d.id='probe';d.textContent='images '+i.length+' decoded '+n;"
      "document.body.appendChild(d);});</script>";
  const auto dom = test::chromium_dom_with_probe(report() / "5-curvature-wrong.html", probe, 5000);
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom.out, m, std::regex("images (\\d+) decoded (\\d+)"))) << dom.out.substr(0, 2000);
  EXPECT_EQ(m[1], m[2]);
  EXPECT_EQ(std::stoi(m[1]), 6);  // a picture and a curvature plot for each of the three tasks
  EXPECT_NE(dom.out.find("this is the rectifying plane at P"), std::string::npos);
  const std::string shot = dir_->file("shot.png");
  const std::string flags = " --headless --no-sandbox --disable-gpu --allow-file-access-from-files --virtual-time-budget=5000 ";
  const auto s = test::run("timeout 120 chromium" + flags + "--window-size=1000,800 --screenshot=" + shot + " 'file://" +
                           (report() / "index.html").string() + "'");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto img = sim::render::read_png(shot);
  EXPECT_EQ(img.width, 1000);
  EXPECT_EQ(img.height, 800);
}

TEST(HtmlReportNames, PageNamesKeepSafeCharactersOnly) {
  EXPECT_EQ(page_name("ann", 0), "1-ann");
  EXPECT_EQ(page_name("../../etc/passwd", 4), "5-______etc_passwd");
  EXPECT_EQ(page_name("", 1), "2-student");
}

}  // namespace
}  // namespace c3d::grader
