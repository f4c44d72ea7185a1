#include "c3d/sim/render/image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/core/errors.h"

namespace c3d::sim::render {

Image::Image(int w, int h, int c)
    : width(w), height(h), channels(c),
      pixels(static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0) * c, 0) {}

void write_png(const Image& image, const std::string& path) {
  if (image.empty() || (image.channels != 1 && image.channels != 3 && image.channels != 4))
    throw Error(path + ": cannot write an empty image or one with " +
                std::to_string(image.channels) + " channels");
  cv::Mat mat(image.height, image.width, CV_8UC(image.channels),
              const_cast<uint8_t*>(image.pixels.data()), image.stride());
  cv::Mat out;
  if (image.channels == 3) cv::cvtColor(mat, out, cv::COLOR_RGB2BGR);
  else if (image.channels == 4) cv::cvtColor(mat, out, cv::COLOR_RGBA2BGRA);
  else out = mat;
  bool ok = false;
  try {
    // Fixed compression parameters: equal images give equal files.
    ok = cv::imwrite(path, out, {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                 cv::IMWRITE_PNG_STRATEGY_DEFAULT});
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot write the PNG (" + e.what() + ")");
  }
  if (!ok) throw Error(path + ": cannot write the PNG");
}

Image read_png(const std::string& path, bool keep_alpha) {
  cv::Mat mat;
  try {
    mat = cv::imread(path, keep_alpha ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the image (" + e.what() + ")");
  }
  if (mat.empty()) throw Error(path + ": cannot read the image (missing or not an image)");
  if (mat.depth() != CV_8U) mat.convertTo(mat, CV_8U, 1.0 / 257.0);
  cv::Mat rgb;
  if (mat.channels() == 4 && keep_alpha) cv::cvtColor(mat, rgb, cv::COLOR_BGRA2RGBA);
  else if (mat.channels() == 4) cv::cvtColor(mat, rgb, cv::COLOR_BGRA2RGB);
  else if (mat.channels() == 1) cv::cvtColor(mat, rgb, cv::COLOR_GRAY2RGB);
  else cv::cvtColor(mat, rgb, cv::COLOR_BGR2RGB);
  Image image(rgb.cols, rgb.rows, rgb.channels());
  for (int y = 0; y < rgb.rows; ++y) std::memcpy(image.row(y), rgb.ptr(y), image.stride());
  return image;
}

ImageDifference compare_images(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    return {255, 1.0};
  ImageDifference d;
  std::size_t over = 0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i) {
    int pixel_max = 0;
    for (int c = 0; c < a.channels; ++c) {
      const std::size_t k = i * a.channels + c;
      pixel_max = std::max(pixel_max, std::abs(int(a.pixels[k]) - int(b.pixels[k])));
    }
    d.max_difference = std::max(d.max_difference, pixel_max);
    if (pixel_max > threshold) ++over;
  }
  d.fraction_over_threshold = n ? double(over) / double(n) : 0.0;
  return d;
}

}  // namespace c3d::sim::render
