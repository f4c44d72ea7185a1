#include "c3d/ar_runtime/rig_sheet.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_family.h"
#include "c3d/core/interaction/pip_layout.h"
#include "c3d/core/interaction/pose.h"
#include "svg_tag.h"

namespace c3d::ar {
namespace {

using svg::num;
constexpr const char* kFont = "font-family=\"DejaVu Sans, sans-serif\"";

/// A portrait page: margins, a title strip at the top, the scale bar at the bottom.
struct PageFrame {
  double width = 0, height = 0;
  static constexpr double kMargin = 10, kTitle = 14, kFooter = 18;
  double x0() const { return kMargin; }
  double y0() const { return kMargin + kTitle; }
  double content_width() const { return width - 2 * kMargin; }
  double content_height() const { return height - 2 * kMargin - kTitle - kFooter; }
};

PageFrame page_frame(const std::string& name) {
  if (name == "a4") return {210.0, 297.0};
  if (name == "letter") return {215.9, 279.4};
  throw ArError("page size '" + name + "' is not known (a4 or letter)");
}

/// One page's content before the page count is known.
struct PageContent {
  std::string title, note;
  std::string body;
  std::vector<SheetTag> tags;
};

/// A tag placed in a layout's own plane (board coordinates in mm, y up).
struct LayoutTag {
  int id;
  double x, y, angle_deg, black_mm, half_extent;
};

struct Layout {
  std::string owner, name;
  std::vector<LayoutTag> tags;
  bool panel = false;  // draw the PIP panel's outline
};

double image_mm(const TagFamily& f, double size_m) { return size_m * 1000.0 * f.total_width() / f.width_at_border(); }

/// In the owner's xy plane (z = 0), facing +z: printable in place.
bool in_plane(const RigTag& t) {
  return std::fabs(t.center.z()) < 1e-9 && std::fabs(t.x.z()) < 1e-9 && std::fabs(t.y.z()) < 1e-9 &&
         t.x.cross(t.y).z() > 0;
}

LayoutTag layout_tag(const TagFamily& f, const RigTag& t) {
  const double a = std::atan2(t.x.y(), t.x.x());
  const double half = image_mm(f, t.size) / 2 * (std::fabs(std::cos(a)) + std::fabs(std::sin(a)));
  return {t.id, 1000 * t.center.x(), 1000 * t.center.y(), a * 180 / M_PI, 1000 * t.size, half};
}

std::string direction_name(const Vec3& v) {
  static const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = 1;
    if ((v - e).norm() < 1e-6) return std::string("+") + names[i];
    if ((v + e).norm() < 1e-6) return std::string("-") + names[i];
  }
  return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")";
}

/// Cuts of [lo, hi] into spans of at most `span`, between the intervals where they can.
std::vector<double> cuts(double lo, double hi, double span, const std::vector<std::pair<double, double>>& intervals) {
  std::vector<double> out{lo};
  double start = lo;
  while (hi - start > span + 1e-9) {
    const double limit = start + span;
    auto inside = [&](double c) {
      for (const auto& [a, b] : intervals)
        if (c > a + 1e-9 && c < b - 1e-9) return true;
      return false;
    };
    double cut = -1e300;
    if (!inside(limit)) cut = limit;
    for (const auto& [a, b] : intervals)
      if (a > start + 1e-9 && a <= limit && !inside(a)) cut = std::max(cut, a);
    if (cut <= start + 1e-9) cut = limit;  // a tag wider than the page: it is cut
    out.push_back(cut);
    start = cut;
  }
  out.push_back(hi);
  return out;
}

/// "(x, y)" (appended, not concatenated from a literal: GCC 12's false -Wrestrict).
std::string point_label(double x, double y) {
  std::string s = "(";
  s.append(num(x)).append(", ").append(num(y)).append(")");
  return s;
}

std::string line(double x0, double y0, double x1, double y1, double w, const std::string& extra = "") {
  return "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
         "\" stroke=\"#000\" stroke-width=\"" + num(w) + "\"" + extra + "/>\n";
}

std::string text(double x, double y, double size, const std::string& s, const std::string& extra = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" " + kFont + " font-size=\"" + num(size) + "\"" + extra +
         ">" + svg::escape(s) + "</text>\n";
}

const std::string kDashed = " stroke-dasharray=\"2 1.5\"";
const std::string kGray = " fill=\"#666\"";

/// The tiles of a layout as pages.
void layout_pages(const TagFamily& family, const Layout& l, const PageFrame& pf, std::vector<PageContent>& pages) {
  // The extent: every tag's image and the origin's mark and axes.
  double x_lo = -6, x_hi = 35, y_lo = -6, y_hi = 35;
  std::vector<std::pair<double, double>> xs, ys;
  for (const auto& t : l.tags) {
    xs.emplace_back(t.x - t.half_extent, t.x + t.half_extent);
    ys.emplace_back(t.y - t.half_extent, t.y + t.half_extent);
    x_lo = std::min(x_lo, xs.back().first);
    x_hi = std::max(x_hi, xs.back().second);
    y_lo = std::min(y_lo, ys.back().first);
    y_hi = std::max(y_hi, ys.back().second);
  }
  if (l.panel) {  // the whole panel, so that its edges are on the paper
    using G = interaction::PanelGeometry;
    x_lo = std::min(x_lo, -1000 * G::kHalfWidth);
    x_hi = std::max(x_hi, 1000 * G::kHalfWidth);
    y_lo = std::min(y_lo, -1000 * G::kHalfHeight);
    y_hi = std::max(y_hi, 1000 * G::kHalfHeight);
  }
  const auto cx = cuts(x_lo, x_hi, pf.content_width(), xs);
  const auto cy = cuts(y_lo, y_hi, pf.content_height(), ys);
  const std::size_t first = pages.size();
  // Tiles from the top-left, row by row (as a poster is assembled).
  for (std::size_t j = cy.size() - 1; j-- > 0;) {
    for (std::size_t i = 0; i + 1 < cx.size(); ++i) {
      const double xa = cx[i], xb = cx[i + 1], ya = cy[j], yb = cy[j + 1];
      auto px = [&](double x) { return pf.x0() + (x - xa); };
      auto py = [&](double y) { return pf.y0() + (yb - y); };
      auto in_tile = [&](double x, double y) { return x >= xa && x < xb + (i + 2 == cx.size() ? 1e-9 : 0) && y >= ya &&
                                                      y < yb + (j + 2 == cy.size() ? 1e-9 : 0); };
      PageContent page;
      std::vector<const LayoutTag*> mine;
      for (const auto& t : l.tags)
        if (in_tile(t.x, t.y)) mine.push_back(&t);
      const bool origin = in_tile(0, 0);
      if (mine.empty() && !origin) continue;
      const int clip = static_cast<int>(pages.size());
      std::string& b = page.body;
      b += "<clipPath id=\"tile" + std::to_string(clip) + "\"><rect x=\"" + num(px(xa)) + "\" y=\"" + num(py(yb)) +
           "\" width=\"" + num(xb - xa) + "\" height=\"" + num(yb - ya) + "\"/></clipPath>\n";
      b += "<g clip-path=\"url(#tile" + std::to_string(clip) + ")\">\n";
      // A 50 mm grid of labelled crosses in the layout's coordinates (to assemble tiles).
      for (double gx = std::ceil(xa / 50) * 50; gx <= xb; gx += 50)
        for (double gy = std::ceil(ya / 50) * 50; gy <= yb; gy += 50) {
          if (gx == 0 && gy == 0) continue;
          b += line(px(gx) - 2, py(gy), px(gx) + 2, py(gy), 0.15) + line(px(gx), py(gy) - 2, px(gx), py(gy) + 2, 0.15);
          b += text(px(gx) + 0.8, py(gy) - 0.8, 1.8, point_label(gx, gy), kGray);
        }
      if (l.panel) {
        using G = interaction::PanelGeometry;
        b += "<rect x=\"" + num(px(-1000 * G::kHalfWidth)) + "\" y=\"" + num(py(1000 * G::kHalfHeight)) +
             "\" width=\"" + num(2000 * G::kHalfWidth) + "\" height=\"" + num(2000 * G::kHalfHeight) +
             "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.3\"" + kDashed + "/>\n";
        b += text(px(-1000 * G::kHalfWidth) + 1, py(1000 * G::kHalfHeight) + 3.5, 2.5,
                  "the panel's edge (" + num(2000 * G::kHalfWidth) + " x " + num(2000 * G::kHalfHeight) + " mm)", kGray);
      }
      // The origin and the axes (under the tags: a tag may sit on them).
      b += "<circle cx=\"" + num(px(0)) + "\" cy=\"" + num(py(0)) + "\" r=\"3\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.3\"/>\n";
      b += line(px(-5), py(0), px(30), py(0), 0.4) + line(px(0), py(-5), px(0), py(30), 0.4);
      b += "<path d=\"M" + num(px(30)) + " " + num(py(0)) + "l-3 -1.2v2.4z M" + num(px(0)) + " " + num(py(30)) +
           "l-1.2 3h2.4z\" fill=\"#000\"/>\n";
      b += text(px(31), py(0) + 1.2, 3.5, "x") + text(px(0) + 1.5, py(31) + 1, 3.5, "y");
      b += text(px(1.5), py(-4.5), 2.2, "origin (0, 0)");
      // Cut edges: where this tile joins the next one.
      if (i > 0) b += line(px(xa), py(yb), px(xa), py(ya), 0.3, kDashed);
      if (i + 2 < cx.size()) b += line(px(xb), py(yb), px(xb), py(ya), 0.3, kDashed);
      if (j + 2 < cy.size()) b += line(px(xa), py(yb), px(xb), py(yb), 0.3, kDashed);
      if (j > 0) b += line(px(xa), py(ya), px(xb), py(ya), 0.3, kDashed);
      for (const auto* t : mine) {  // below the tag, or above it at the tile's bottom edge
        const bool below = t->y - t->half_extent - 3.5 >= ya;
        b += text(px(t->x) - t->half_extent, below ? py(t->y) + t->half_extent + 3 : py(t->y) - t->half_extent - 1,
                  2.5, "tag " + std::to_string(t->id), kGray);
      }
      for (const auto* t : mine) {
        b += svg::tag(family, t->id, t->black_mm, px(t->x), py(t->y), t->angle_deg);
        page.tags.push_back({t->id, l.owner, l.owner == "world" ? "board" : "layout", px(t->x), py(t->y), t->black_mm});
      }
      b += "</g>\n";
      page.title = l.name + ": x " + num(xa) + " to " + num(xb) + " mm, y " + num(ya) + " to " + num(yb) + " mm (" +
                   l.owner + " coordinates)";
      pages.push_back(std::move(page));
    }
  }
  const std::size_t n = pages.size() - first;
  if (n > 1)
    for (std::size_t k = first; k < pages.size(); ++k)
      pages[k].note = "tile " + std::to_string(k - first + 1) + " of " + std::to_string(n) +
                      ": cut at the dashed edges, join by the coordinates; ";
}

struct Piece {
  std::string owner, role;
  RigTag tag;
  std::string label1, label2, label3;
};

void piece_pages(const TagFamily& family, const std::vector<Piece>& pieces, const PageFrame& pf,
                 std::vector<PageContent>& pages) {
  constexpr double kQuiet = 3, kGap = 3, kLabel = 11;
  std::optional<PageContent> page;
  double x = 0, y = 0, row = 0;
  auto flush = [&] {
    if (page) pages.push_back(std::move(*page));
    page.reset();
  };
  for (const auto& p : pieces) {
    const double img = image_mm(family, p.tag.size);
    const double w = std::max(img + 2 * kQuiet, 60.0), h = img + 2 * kQuiet + kLabel;
    if (w > pf.content_width() || h > pf.content_height())
      throw ArError(p.owner + " tag " + std::to_string(p.tag.id) + " is " + num(img) +
                    " mm across printed: larger than the page");
    if (page && x + w > pf.content_width() + 1e-9) {
      x = 0;
      y += row + kGap;
      row = 0;
    }
    if (page && y + h > pf.content_height() + 1e-9) flush();
    if (!page) {
      page.emplace();
      page->title = "cut-out pieces: each tag to mount on its device as labelled";
      x = y = row = 0;
    }
    const double left = pf.x0() + x, top = pf.y0() + y;
    const double cx = left + w / 2, cy = top + kQuiet + img / 2;
    std::string& b = page->body;
    b += "<rect x=\"" + num(cx - img / 2 - kQuiet) + "\" y=\"" + num(top) + "\" width=\"" + num(img + 2 * kQuiet) +
         "\" height=\"" + num(img + 2 * kQuiet) + "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.2\"" + kDashed +
         "/>\n";
    b += svg::tag(family, p.tag.id, 1000 * p.tag.size, cx, cy, 0);
    b += text(left, top + img + 2 * kQuiet + 3.5, 2.8, p.label1);
    b += text(left, top + img + 2 * kQuiet + 6.5, 2.2, p.label2, kGray);
    b += text(left, top + img + 2 * kQuiet + 9.3, 2.2, p.label3, kGray);
    page->tags.push_back({p.tag.id, p.owner, p.role, cx, cy, 1000 * p.tag.size});
    x += w + kGap;
    row = std::max(row, h);
  }
  flush();
}

std::string mm3(const Vec3& v) {
  return "(" + num(1000 * v.x()) + ", " + num(1000 * v.y()) + ", " + num(1000 * v.z()) + ") mm";
}

Piece make_piece(const std::string& owner, const std::string& role, const RigTag& t, const std::string& what) {
  Piece p{owner, role, t, owner + " " + what + " " + std::to_string(t.id) + " (" + num(1000 * t.size) + " mm black)",
          "centre " + mm3(t.center), "faces " + direction_name(t.x.cross(t.y)) + ", top edge towards " +
          direction_name(t.y)};
  return p;
}

std::string page_svg(const PageFrame& pf, const PageContent& c, std::size_t k, std::size_t n, const std::string& family) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  num(pf.width) + "mm\" height=\"" + num(pf.height) + "mm\" viewBox=\"0 0 " + num(pf.width) + " " +
                  num(pf.height) + "\">\n";
  s += "<rect width=\"" + num(pf.width) + "\" height=\"" + num(pf.height) + "\" fill=\"#fff\"/>\n";
  s += text(PageFrame::kMargin, PageFrame::kMargin + 4, 3.5, c.title);
  s += text(PageFrame::kMargin, PageFrame::kMargin + 9, 2.5,
            c.note + "c3d-ar print-rig, " + family + ", page " + std::to_string(k) + " of " + std::to_string(n) +
                ": print at 100 % (actual size, not fit to page)",
            kGray);
  s += c.body;
  // The scale bar: 100 mm with a tick every centimetre.
  const double y = pf.height - PageFrame::kMargin - 8, x0 = PageFrame::kMargin;
  s += line(x0, y, x0 + 100, y, 0.5);
  for (int i = 0; i <= 10; ++i) s += line(x0 + 10 * i, y - (i % 5 == 0 ? 3 : 1.8), x0 + 10 * i, y, 0.3);
  s += text(x0, y + 4.5, 2.8, "10 cm: this bar must measure 100 mm, else the printer scaled the page");
  s += "</svg>\n";
  return s;
}

}  // namespace

std::vector<SheetPage> rig_sheet(const Rig& rig, const SheetOptions& options) {
  const PageFrame pf = page_frame(options.page);
  const TagFamily family(rig.family);
  std::vector<PageContent> contents;
  std::vector<Piece> pieces;
  Layout world{"world", "world board", {}, false};
  for (const auto& t : rig.world) {
    if (in_plane(t)) world.tags.push_back(layout_tag(family, t));
    else pieces.push_back(make_piece("world", "piece", t, "tag"));
  }
  layout_pages(family, world, pf, contents);
  for (const auto& d : rig.devices) {
    const auto name = interaction::parse_device_name(d.name);
    Layout l{d.name, d.name + " layout (its origin on the device origin)", {}, false};
    l.panel = name && name->type == interaction::DeviceType::Pip;
    if (l.panel) l.name = d.name + " panel";
    for (const auto& t : d.tags) {
      if (in_plane(t)) l.tags.push_back(layout_tag(family, t));
      else pieces.push_back(make_piece(d.name, "piece", t, "tag"));
    }
    if (!l.tags.empty()) layout_pages(family, l, pf, contents);
    if (d.button_tag) {
      RigTag b;
      if (d.button_placement) b = *d.button_placement;
      else {
        b.id = *d.button_tag;
        b.size = d.tags.empty() ? 0.03 : d.tags.front().size;
      }
      Piece p = make_piece(d.name, "button", b, "button marker");
      p.label1 += d.button_when_hidden ? ", pressed while covered" : ", pressed while seen";
      if (!d.button_placement) {
        p.label2 = "placement not in the rig (any free spot)";
        p.label3.clear();
      }
      pieces.push_back(p);
    }
  }
  piece_pages(family, pieces, pf, contents);
  std::vector<SheetPage> out;
  for (std::size_t k = 0; k < contents.size(); ++k) {
    SheetPage p;
    p.width_mm = pf.width;
    p.height_mm = pf.height;
    p.title = contents[k].title;
    p.tags = contents[k].tags;
    p.svg = page_svg(pf, contents[k], k + 1, contents.size(), rig.family);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::string> sheet_file_names(const std::string& path, std::size_t pages) {
  if (pages == 1) return {path};
  const std::filesystem::path p(path);
  std::vector<std::string> out;
  for (std::size_t k = 1; k <= pages; ++k)
    out.push_back((p.parent_path() / (p.stem().string() + "-" + std::to_string(k) + p.extension().string())).string());
  return out;
}

std::vector<std::string> write_rig_sheet(const Rig& rig, const std::string& path, const SheetOptions& options) {
  const auto pages = rig_sheet(rig, options);
  const auto names = sheet_file_names(path, pages.size());
  for (std::size_t k = 0; k < pages.size(); ++k) {
    std::ofstream f(names[k], std::ios::binary);
    f << pages[k].svg;
    if (!f) throw ArError("cannot write " + names[k]);
  }
  return names;
}

}  // namespace c3d::ar
