#pragma once
// Header-only bridges between Image and OpenCV's cv::Mat for callers that use
// OpenCV themselves (the AR runtime's camera frames are BGR cv::Mats). The
// renderer's library does not expose OpenCV; including this header needs
// OpenCV's core module on the include path and linked.
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/sim/render/image.h"

namespace c3d::sim::render {

/// An 8-bit BGR, BGRA or grey cv::Mat as an Image (RGB, RGBA or grey).
inline Image image_from_mat(const cv::Mat& mat) {
  cv::Mat converted;
  int channels = mat.channels();
  if (channels == 3) cv::cvtColor(mat, converted, cv::COLOR_BGR2RGB);
  else if (channels == 4) cv::cvtColor(mat, converted, cv::COLOR_BGRA2RGBA);
  else converted = mat;
  Image image(converted.cols, converted.rows, channels);
  for (int y = 0; y < converted.rows; ++y)
    std::memcpy(image.row(y), converted.ptr(y), image.stride());
  return image;
}

/// An Image as a cv::Mat: BGR, BGRA or grey (a copy).
inline cv::Mat mat_from_image(const Image& image) {
  cv::Mat mat(image.height, image.width, CV_8UC(image.channels));
  for (int y = 0; y < image.height; ++y) std::memcpy(mat.ptr(y), image.row(y), image.stride());
  if (image.channels == 3) cv::cvtColor(mat, mat, cv::COLOR_RGB2BGR);
  else if (image.channels == 4) cv::cvtColor(mat, mat, cv::COLOR_RGBA2BGRA);
  return mat;
}

}  // namespace c3d::sim::render
