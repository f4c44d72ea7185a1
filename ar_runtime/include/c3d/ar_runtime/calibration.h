#pragma once
// Camera calibration from chessboard images with OpenCV (findChessboardCorners,
// cornerSubPix, calibrateCamera): the camera model and its RMS reprojection
// error, for `c3d-ar calibrate`.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"

namespace c3d::ar {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // corners where four squares meet, across and down
  double square = 0.025;          // edge of a square, metres
  /// Keep k3 at 0 (OpenCV's CALIB_FIX_K3): with a webcam's mild distortion
  /// a free k3 fits the board's views and extrapolates badly to the corners.
  bool fix_k3 = true;
};

struct CalibrationResult {
  CameraModel camera;             // with avg_reprojection_error set (RMS, pixels)
  std::vector<std::string> used;      // images where the board was found
  std::vector<std::string> rejected;  // images where it was not
  std::vector<double> view_errors;    // RMS per used image (pixels)
};

/// Calibrates from images (all of one size) named by `names` (for messages).
/// Throws ArError for images of different sizes, or when fewer than 3 show
/// the board.
CalibrationResult calibrate_chessboard(const std::vector<cv::Mat>& images, const std::vector<std::string>& names,
                                       const ChessboardSpec& spec);

/// A chessboard image (8-bit gray) with `spec`'s inner corners, `pixels` per
/// square and a white margin of one square: the texture the tests and the
/// synthetic camera draw.
cv::Mat chessboard_texture(const ChessboardSpec& spec, int pixels_per_square);

}  // namespace c3d::ar
