#include "svg_tag.h"

#include <cmath>
#include <cstdio>

namespace c3d::ar::svg {

std::string num(double v) {
  if (std::fabs(v) < 5e-5) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s(buf);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string tag(const TagFamily& family, int id, double black_mm, double cx, double cy, double angle_deg) {
  const cv::Mat bits = family.bitmap(id);
  const double cell = black_mm / family.width_at_border();
  const double w = cell * bits.cols, h0 = -w / 2;
  std::string out = "<g transform=\"translate(" + num(cx) + " " + num(cy) + ")";
  if (std::fabs(angle_deg) > 1e-9) out += " rotate(" + num(-angle_deg) + ")";
  out += "\"><rect x=\"" + num(h0) + "\" y=\"" + num(h0) + "\" width=\"" + num(w) + "\" height=\"" + num(w) +
         "\" fill=\"#fff\"/><path fill=\"#000\" d=\"";
  // Runs of black cells per row: one path, so that neighbouring cells have no
  // anti-aliased seam between them.
  for (int r = 0; r < bits.rows; ++r) {
    for (int c = 0; c < bits.cols;) {
      if (bits.at<uint8_t>(r, c) >= 128) {
        ++c;
        continue;
      }
      int e = c;
      while (e < bits.cols && bits.at<uint8_t>(r, e) < 128) ++e;
      out += "M" + num(h0 + c * cell) + " " + num(h0 + r * cell) + "h" + num((e - c) * cell) + "v" + num(cell) + "h" +
             num(-(e - c) * cell) + "z";
      c = e;
    }
  }
  out += "\"/></g>\n";
  return out;
}

}  // namespace c3d::ar::svg
