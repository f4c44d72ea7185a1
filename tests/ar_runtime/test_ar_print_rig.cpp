// c3d-ar print-rig: the sheets are SVG in true millimetres, deterministic,
// tile a board larger than a page without cutting a tag, and, rasterized by
// headless chromium at a known scale, show every tag of each page to the
// project's detector with its id, at its size (1 %) and, on the world board,
// where the rig puts it (0.5 mm).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "ar_test_support.h"
#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/rig_sheet.h"
#include "c3d/ar_runtime/tag_detector.h"
#include "c3d/ar_runtime/tag_family.h"

namespace c3d::ar {
namespace {

namespace fs = std::filesystem;
const std::string kTool = std::string(C3D_BINARY_DIR) + "/bin/c3d-ar";

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("c3d_ar_print_" + std::to_string(getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

int shell(const std::string& cmd) {
  const int s = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

/// A board that fits a page (one tag turned 30 degrees), a PIP laid out in
/// its plane, a pen with a top tag and a placed button marker.
Rig compact_rig() {
  return parse_rig(nlohmann::ordered_json::parse(R"({
    "family": "tag36h11",
    "world": {"tags": [
      {"id": 0, "size": 0.04, "center": [-0.035, 0.035, 0.0]},
      {"id": 1, "size": 0.04, "center": [0.035, 0.035, 0.0]},
      {"id": 2, "size": 0.04, "center": [-0.035, -0.035, 0.0]},
      {"id": 3, "size": 0.04, "center": [0.035, -0.035, 0.0]},
      {"id": 4, "size": 0.03, "center": [0.0, -0.11, 0.0], "x": [0.8660254037844387, 0.5, 0], "y": [-0.5, 0.8660254037844387, 0]}]},
    "devices": {
      "pen0": {"tags": [{"id": 10, "size": 0.03, "center": [-0.07, 0.0, 0.005]}],
               "button": {"tag": 11, "size": 0.02, "center": [-0.11, 0.0, 0.005]}},
      "pip0": {"tags": [{"id": 30, "size": 0.04, "center": [-0.05, 0.0, 0.0]},
                        {"id": 31, "size": 0.04, "center": [0.05, 0.0, 0.0]}]}
    }
  })"));
}

const std::string kClosedLoopRig = std::string(C3D_SOURCE_DIR) + "/recordings/ar/closed_loop_rig.json";

std::multiset<int> rig_ids(const Rig& rig) {
  std::multiset<int> ids;
  for (const auto& t : rig.world) ids.insert(t.id);
  for (const auto& d : rig.devices) {
    for (const auto& t : d.tags) ids.insert(t.id);
    if (d.button_tag) ids.insert(*d.button_tag);
  }
  return ids;
}

TEST(ArPrintRig, PagesAreInMillimetresAndTheSameRigGivesTheSameBytes) {
  const auto a = rig_sheet(compact_rig()), b = rig_sheet(compact_rig());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].svg, b[k].svg);
  EXPECT_NE(a[0].svg.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""), std::string::npos);
  SheetOptions letter;
  letter.page = "letter";
  EXPECT_NE(rig_sheet(compact_rig(), letter)[0].svg.find("width=\"215.9mm\" height=\"279.4mm\""), std::string::npos);
  letter.page = "a3";
  EXPECT_THROW(rig_sheet(compact_rig(), letter), ArError);
  // The board; the PIP panel (340 mm wide: two tiles, a tag on each); the pieces.
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].tags.size(), 5u);
  EXPECT_EQ(a[1].tags.size(), 1u);
  EXPECT_EQ(a[2].tags.size(), 1u);
  EXPECT_NE(a[1].svg.find("the panel's edge (340 x 240 mm)"), std::string::npos);
  ASSERT_EQ(a[3].tags.size(), 2u);
  EXPECT_EQ(a[3].tags[1].role, "button");
  EXPECT_NE(a[3].svg.find("pen0 tag 10 (30 mm black)"), std::string::npos);
  EXPECT_NE(a[3].svg.find("centre (-70, 0, 5) mm"), std::string::npos);
  EXPECT_NE(a[3].svg.find("faces +z, top edge towards +y"), std::string::npos);
}

TEST(ArPrintRig, ABoardLargerThanAPageIsTiledWithoutCuttingATag) {
  for (const std::string page : {"a4", "letter"}) {
    SheetOptions o;
    o.page = page;
    const Rig rig = read_rig_file(kClosedLoopRig);
    const auto pages = rig_sheet(rig, o);
    std::multiset<int> printed;
    const TagFamily family(rig.family);
    for (const auto& p : pages)
      for (const auto& t : p.tags) {
        printed.insert(t.id);
        // Inside the content area: margins 10 mm, title 14 mm, footer 18 mm.
        const double half = t.black_mm * family.total_width() / family.width_at_border() / 2;
        EXPECT_GE(t.x_mm - half, 10 - 1e-9) << page << " tag " << t.id;
        EXPECT_LE(t.x_mm + half, p.width_mm - 10 + 1e-9) << page << " tag " << t.id;
        EXPECT_GE(t.y_mm - half, 24 - 1e-9) << page << " tag " << t.id;
        EXPECT_LE(t.y_mm + half, p.height_mm - 28 + 1e-9) << page << " tag " << t.id;
      }
    EXPECT_EQ(printed, rig_ids(rig)) << page;  // every tag once, the button marker too
    EXPECT_GT(pages.size(), 2u);
  }
}

TEST(ArPrintRig, WritesNumberedFilesForSeveralPages) {
  ASSERT_TRUE(fs::exists(kTool)) << "build the c3d-ar target";
  TempDir dir;
  EXPECT_EQ(shell(kTool + " print-rig " + kClosedLoopRig + " -o " + (dir / "sheet.svg")), 0);
  const auto n = rig_sheet(read_rig_file(kClosedLoopRig)).size();
  for (std::size_t k = 1; k <= n; ++k) EXPECT_TRUE(fs::exists(dir / ("sheet-" + std::to_string(k) + ".svg")));
  EXPECT_FALSE(fs::exists(dir / "sheet.svg"));
  EXPECT_EQ(sheet_file_names("a/s.svg", 1), std::vector<std::string>{"a/s.svg"});
  EXPECT_EQ(shell(kTool + " print-rig " + (dir / "none.json") + " -o " + (dir / "x.svg")), 1);
  EXPECT_EQ(shell(kTool + " print-rig " + kClosedLoopRig + " -o " + (dir / "x.svg") + " --page a3"), 2);
  EXPECT_EQ(shell(kTool + " print-rig " + kClosedLoopRig), 2);
}

/// Chromium's screenshot of the SVG pages (one page of HTML holding them as
/// images, one above the other: one chromium start for all) at `scale`
/// device pixels per CSS pixel; each page cut out of it.
std::vector<cv::Mat> rasterize(const TempDir& dir, const std::vector<SheetPage>& pages, double scale) {
  const double css_per_mm = 96 / 25.4;
  std::string html = "<!DOCTYPE html><html><body style=\"margin:0\">";
  double height_mm = 0;
  for (std::size_t k = 0; k < pages.size(); ++k) {
    // Appended piece by piece (GCC 12's false -Wrestrict on literal + string chains).
    std::string name = "p";
    name.append(std::to_string(k)).append(".svg");
    std::ofstream(dir / name) << pages[k].svg;
    html.append("<img src=\"").append(name).append("\" style=\"display:block;width:");
    html.append(std::to_string(pages[k].width_mm)).append("mm;height:").append(std::to_string(pages[k].height_mm));
    html.append("mm\">");
    height_mm += pages[k].height_mm;
  }
  std::ofstream(dir / "pages.html") << html << "</body></html>";
  const int w = static_cast<int>(std::ceil(pages[0].width_mm * css_per_mm));
  const int h = static_cast<int>(std::ceil(height_mm * css_per_mm));
  const std::string png = dir / "pages.png";
  const std::string cmd = "timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                          "--allow-file-access-from-files --force-device-scale-factor=" +
                          std::to_string(scale) + " --window-size=" + std::to_string(w) + "," + std::to_string(h) +
                          " --screenshot=" + png + " 'file://" + (dir / "pages.html") + "'";
  EXPECT_EQ(shell(cmd), 0) << cmd;
  const cv::Mat all = cv::imread(png, cv::IMREAD_GRAYSCALE);
  std::vector<cv::Mat> out;
  if (all.empty()) return out;
  const double px_per_mm = scale * css_per_mm;
  double top_mm = 0;
  for (const auto& p : pages) {
    const int y0 = static_cast<int>(std::lround(top_mm * px_per_mm));
    const int y1 = std::min(all.rows, static_cast<int>(std::lround((top_mm + p.height_mm) * px_per_mm)));
    out.push_back(all.rowRange(y0, y1).clone());
    top_mm += p.height_mm;
  }
  return out;
}

double edge_px(const TagDetection& d) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += cv::norm(d.corners[i] - d.corners[(i + 1) % 4]);
  return sum / 4;
}

void check_printed(const Rig& rig, const std::string& page_size) {
  if (shell("command -v chromium") != 0) GTEST_SKIP() << "chromium is not installed";
  TempDir dir;
  SheetOptions o;
  o.page = page_size;
  const auto pages = rig_sheet(rig, o);
  constexpr double kScale = 2;
  const double px_per_mm = kScale * 96 / 25.4;
  DetectorOptions dopt;
  dopt.family = rig.family;
  TagDetector detector(dopt);
  std::map<int, Vec3> world;
  for (const auto& t : rig.world) world[t.id] = 1000 * t.center;
  std::multiset<int> seen;
  double worst_size = 0, worst_offset = 0;  // reported for docs/ar.md
  const auto images = rasterize(dir, pages, kScale);
  ASSERT_EQ(images.size(), pages.size());
  for (std::size_t k = 0; k < pages.size(); ++k) {
    const cv::Mat& image = images[k];
    EXPECT_EQ(image.cols, static_cast<int>(std::ceil(pages[k].width_mm * 96 / 25.4)) * kScale);
    const auto found = detector.detect(image);
    std::map<int, const TagDetection*> by_id;
    for (const auto& d : found) by_id[d.id] = &d;
    std::set<int> expected;
    for (const auto& t : pages[k].tags) expected.insert(t.id);
    std::set<int> got;
    for (const auto& d : found) got.insert(d.id);
    EXPECT_EQ(got, expected) << "page " << k + 1 << ": " << pages[k].title;
    for (const auto& t : pages[k].tags) {
      if (!by_id.count(t.id)) continue;
      seen.insert(t.id);
      const TagDetection& d = *by_id[t.id];
      const double size = edge_px(d);
      EXPECT_NEAR(size / (t.black_mm * px_per_mm), 1.0, 0.01) << "tag " << t.id << " " << size << " px";
      worst_size = std::max(worst_size, std::fabs(size / (t.black_mm * px_per_mm) - 1));
      // Where the page says (OpenCV's pixel centres are half a pixel from chromium's edges).
      EXPECT_NEAR((d.center.x + 0.5) / px_per_mm, t.x_mm, 0.5) << "tag " << t.id;
      EXPECT_NEAR((d.center.y + 0.5) / px_per_mm, t.y_mm, 0.5) << "tag " << t.id;
    }
    // The world board: the tags' offsets on paper are the rig's (y up on the page).
    for (const auto& a : pages[k].tags)
      for (const auto& b : pages[k].tags) {
        if (a.role != "board" || b.role != "board" || a.id >= b.id || !by_id.count(a.id) || !by_id.count(b.id)) continue;
        const cv::Point2d d = (by_id[b.id]->center - by_id[a.id]->center) / px_per_mm;
        const Vec3 r = world[b.id] - world[a.id];
        EXPECT_NEAR(d.x, r.x(), 0.5) << "tags " << a.id << " and " << b.id;
        EXPECT_NEAR(-d.y, r.y(), 0.5) << "tags " << a.id << " and " << b.id;
        worst_offset = std::max({worst_offset, std::fabs(d.x - r.x()), std::fabs(-d.y - r.y())});
      }
  }
  EXPECT_EQ(seen, rig_ids(rig));
  std::printf("%zu pages, %zu tags: worst size error %.3f %%, worst board offset error %.3f mm at %.2f px/mm\n",
              pages.size(), seen.size(), 100 * worst_size, worst_offset, px_per_mm);
}

TEST(ArPrintRig, ChromiumRasterizedPagesShowEveryTagAtItsSizeAndPlace) { check_printed(compact_rig(), "a4"); }

TEST(ArPrintRig, ChromiumRasterizedTiledExampleRigOnLetter) {
  check_printed(read_rig_file(std::string(C3D_SOURCE_DIR) + "/recordings/ar/example_rig.json"), "letter");
}

}  // namespace
}  // namespace c3d::ar
