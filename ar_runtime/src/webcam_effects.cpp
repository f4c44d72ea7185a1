#include "c3d/ar_runtime/webcam_effects.h"

#include <algorithm>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

namespace {

/// The normalized (undistorted) image coordinates of every pixel of `real`.
std::vector<cv::Point2d> normalized_pixels(const CameraModel& real) {
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<std::size_t>(real.width) * static_cast<std::size_t>(real.height));
  for (int v = 0; v < real.height; ++v)
    for (int u = 0; u < real.width; ++u) pixels.emplace_back(u, v);
  std::vector<cv::Point2d> normalized;
  // Iterated to convergence: the default 5 iterations leave ~0.1 px in the
  // corners of a strongly distorted webcam.
  cv::undistortPoints(pixels, normalized, cv::Mat(real.camera_matrix()), real.distortion_mat(), cv::noArray(),
                      cv::noArray(), cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  return normalized;
}

}  // namespace

CameraModel WebcamSimulator::ideal_for(const CameraModel& real) {
  const auto n = normalized_pixels(real);
  double scale = 1.0;
  for (const auto& p : n) {
    // The ideal pixel of p at focal f*s: cx + fx*s*x must stay within [0, width-1].
    if (p.x != 0) scale = std::min(scale, (p.x > 0 ? real.width - 1 - real.cx : real.cx) / std::abs(real.fx * p.x));
    if (p.y != 0) scale = std::min(scale, (p.y > 0 ? real.height - 1 - real.cy : real.cy) / std::abs(real.fy * p.y));
  }
  scale *= 0.995;  // a margin for bilinear sampling at the very edge
  return CameraModel::pinhole(real.width, real.height, real.fx * scale, real.fy * scale, real.cx, real.cy);
}

WebcamSimulator::WebcamSimulator(const CameraModel& real, const CameraModel& ideal, WebcamEffects effects)
    : real_(real), ideal_(ideal), effects_(effects) {
  if (ideal.has_distortion()) throw ArError("the ideal camera of a webcam simulation must have no distortion");
  if (effects.jpeg_quality < 0 || effects.jpeg_quality > 100) throw ArError("jpeg_quality must be 0..100");
  if (!(effects.blur_sigma_px >= 0) || !(effects.noise_sigma >= 0)) throw ArError("blur and noise must be >= 0");
  const auto n = normalized_pixels(real);
  map_x_.create(real.height, real.width, CV_32FC1);
  map_y_.create(real.height, real.width, CV_32FC1);
  for (int v = 0; v < real.height; ++v)
    for (int u = 0; u < real.width; ++u) {
      const auto& p = n[static_cast<std::size_t>(v) * static_cast<std::size_t>(real.width) + static_cast<std::size_t>(u)];
      map_x_.at<float>(v, u) = static_cast<float>(ideal.cx + ideal.fx * p.x);
      map_y_.at<float>(v, u) = static_cast<float>(ideal.cy + ideal.fy * p.y);
    }
}

cv::Mat WebcamSimulator::apply(const cv::Mat& ideal_image, int64_t index) {
  if (ideal_image.cols != ideal_.width || ideal_image.rows != ideal_.height)
    throw ArError("webcam simulation: the ideal image is not the ideal camera's size");
  cv::Mat out;
  cv::remap(ideal_image, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  if (effects_.blur_sigma_px > 0) cv::GaussianBlur(out, out, cv::Size(0, 0), effects_.blur_sigma_px);
  if (effects_.noise_sigma > 0) {
    constexpr int kBank = 16;
    if (noise_.empty() || noise_[0].size() != out.size() || noise_[0].channels() != out.channels()) {
      noise_.clear();
      cv::RNG rng(effects_.seed);
      for (int k = 0; k < kBank; ++k) {
        cv::Mat n(out.size(), CV_16SC(out.channels()));
        rng.fill(n, cv::RNG::NORMAL, 0.0, effects_.noise_sigma);  // rounded to whole grey levels
        noise_.push_back(n);
      }
    }
    // Frame i takes a bank entry by a hash of i (not i mod 16, so that a
    // still scene does not show a 16-frame cycle).
    const uint64_t h = (static_cast<uint64_t>(index) + effects_.seed) * 0x9e3779b97f4a7c15ull;
    cv::add(out, noise_[static_cast<std::size_t>((h >> 32) % kBank)], out, cv::noArray(), out.depth());
  }
  if (effects_.jpeg_quality > 0) {
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", out, jpeg, {cv::IMWRITE_JPEG_QUALITY, effects_.jpeg_quality});
    out = cv::imdecode(jpeg, cv::IMREAD_UNCHANGED);
  }
  return out;
}

}  // namespace c3d::ar
