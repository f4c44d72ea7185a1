#pragma once
// An 8-bit image in memory, rows from the top (row 0 is the top row, as in
// OpenCV and PNG files), channels interleaved: 1 grey, 3 RGB or 4 RGBA. The
// renderer returns RGB images; textures and backgrounds may have 1, 3 or 4
// channels. PNG reading and writing are exact (lossless, no metadata that
// varies between runs), so equal images give byte-identical files.
#include <cstdint>
#include <string>
#include <vector>

namespace c3d::sim::render {

struct Image {
  int width = 0, height = 0;
  int channels = 3;             // 1 grey, 3 RGB, 4 RGBA
  std::vector<uint8_t> pixels;  // width * height * channels bytes, top row first

  Image() = default;
  /// A width x height image filled with zeros.
  Image(int width, int height, int channels);

  bool empty() const { return width <= 0 || height <= 0; }
  std::size_t stride() const { return static_cast<std::size_t>(width) * channels; }
  uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * stride(); }
  const uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * stride(); }
  /// Pointer to the first channel of pixel (x, y), x to the right, y down.
  uint8_t* at(int x, int y) { return row(y) + static_cast<std::size_t>(x) * channels; }
  const uint8_t* at(int x, int y) const { return row(y) + static_cast<std::size_t>(x) * channels; }
  bool operator==(const Image&) const = default;
};

/// Writes a PNG (grey, RGB or RGBA). Throws c3d::Error if it cannot be written.
void write_png(const Image& image, const std::string& path);
/// Reads a PNG as RGB (channels = 3) or, with keep_alpha, RGBA when it has
/// alpha. Throws c3d::Error naming the file if it cannot be read.
Image read_png(const std::string& path, bool keep_alpha = false);

/// Per-channel comparison of two images of equal size: the largest absolute
/// difference and the fraction of pixels that differ by more than `threshold`
/// in any channel (golden tests). Different sizes or channel counts give
/// max_difference 255 and fraction 1.
struct ImageDifference {
  int max_difference = 0;
  double fraction_over_threshold = 0;
};
ImageDifference compare_images(const Image& a, const Image& b, int threshold);

}  // namespace c3d::sim::render
