#pragma once
// What a cheap webcam does to the ideal image of the closed loop, so that the
// synthetic camera can stand in for one: lens distortion (OpenCV's model, the
// one calibration recovers), optical blur, sensor noise and JPEG compression
// (MJPG is what USB webcams send at 30 fps). All of it seeded: the same
// frame index gives the same bytes. The noise comes from a bank of 16 seeded
// noise images (drawing 2.8 million normal samples per 720p frame would
// cost more than rendering it), one chosen per frame.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"

namespace c3d::ar {

struct WebcamEffects {
  double blur_sigma_px = 0;  // Gaussian point spread (pixels); 0: none
  double noise_sigma = 0;    // Gaussian sensor noise (8-bit grey levels); 0: none
  int jpeg_quality = 0;      // 1..100; 0: no compression
  uint64_t seed = 1;
};

/// Turns ideal pinhole images into a real camera's: the real camera
/// (`real`, with distortion) and the ideal pinhole camera the frames are
/// rendered with (`ideal`, same size; a wider one so that the distorted
/// corners of the image have something to show: ideal_for()).
class WebcamSimulator {
 public:
  WebcamSimulator(const CameraModel& real, const CameraModel& ideal, WebcamEffects effects);

  /// The pinhole camera to render with for `real`: the same size, its
  /// focal lengths shrunk until every distorted pixel of `real` falls inside.
  static CameraModel ideal_for(const CameraModel& real);

  /// The real camera's frame `index` from the ideal image (8-bit, 1 or 3 channels).
  cv::Mat apply(const cv::Mat& ideal_image, int64_t index);

 private:
  CameraModel real_, ideal_;
  WebcamEffects effects_;
  cv::Mat map_x_, map_y_;  // real pixel -> ideal pixel
  std::vector<cv::Mat> noise_;  // the bank, made on first use (its channel count is the images')
};

}  // namespace c3d::ar
