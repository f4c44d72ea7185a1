#include "c3d/sim/render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/core/errors.h"
#include "font_rasterizer.h"

namespace c3d::sim::render {

std::vector<std::size_t> contact_sheet_frames(std::size_t n, std::size_t count) {
  std::vector<std::size_t> out;
  if (n == 0 || count == 0) return out;
  if (count == 1 || n == 1) return {0};
  const std::size_t m = std::min(n, count);
  for (std::size_t i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(std::llround(double(i) * double(n - 1) / double(m - 1)));
    if (out.empty() || k != out.back()) out.push_back(k);
  }
  return out;
}

Image make_contact_sheet(const std::vector<ContactFrame>& frames, int columns, int thumb_width,
                         const std::string& font_path) {
  if (frames.empty()) throw Error("a contact sheet needs at least one frame");
  const Image& first = frames.front().image;
  for (const auto& f : frames)
    if (f.image.width != first.width || f.image.height != first.height || f.image.channels != 3)
      throw Error("the frames of a contact sheet must be RGB images of one size");
  columns = std::max(1, std::min<int>(columns, static_cast<int>(frames.size())));
  thumb_width = std::max(16, thumb_width);
  const int thumb_height = std::max(1, static_cast<int>(std::lround(double(thumb_width) * first.height / first.width)));
  constexpr int kGap = 6, kCaption = 22;
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  Image sheet(kGap + columns * (thumb_width + kGap), kGap + rows * (thumb_height + kCaption + kGap), 3);
  detail::fill_rect(sheet, 0, 0, float(sheet.width), float(sheet.height), {0.93f, 0.93f, 0.93f, 1});
  detail::FontRasterizer font(font_path);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const int x = kGap + col * (thumb_width + kGap), y = kGap + row * (thumb_height + kCaption + kGap);
    const Image& im = frames[i].image;
    cv::Mat src(im.height, im.width, CV_8UC3, const_cast<uint8_t*>(im.pixels.data()), im.stride());
    cv::Mat thumb;
    cv::resize(src, thumb, cv::Size(thumb_width, thumb_height), 0, 0, cv::INTER_AREA);
    for (int r = 0; r < thumb_height; ++r) std::memcpy(sheet.at(x, y + r), thumb.ptr(r), thumb_width * 3);
    char caption[64];
    std::snprintf(caption, sizeof caption, "t = %.2f s", frames[i].time);
    font.draw(sheet, float(x + 4), float(y + thumb_height + 16), caption, 14, {0.1f, 0.1f, 0.1f, 1});
  }
  return sheet;
}

}  // namespace c3d::sim::render
