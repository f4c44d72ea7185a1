#pragma once
// Camera calibration with OpenCV's calibrateCamera, for `c3d-ar calibrate`:
// from chessboard images (findChessboardCorners, cornerSubPix), or from the
// tags of a rig's world board (AprilTag corners by id), the camera model and
// its RMS reprojection error. The tag board needs no chessboard printed and
// counts in views that show only part of it: every tag is known by its id.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/rig.h"

namespace c3d::ar {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // corners where four squares meet, across and down
  double square = 0.025;          // edge of a square, metres
  /// Keep k3 at 0 (OpenCV's CALIB_FIX_K3): with a webcam's mild distortion
  /// a free k3 fits the board's views and extrapolates badly to the corners.
  bool fix_k3 = true;
};

/// A flat board of AprilTags as the target: a rig's world board.
struct TagBoardSpec {
  std::vector<RigTag> tags;   // in one plane
  std::string family = "tag36h11";
  /// A view counts when it shows at least this many of the board's tags.
  int min_tags = 4;
  bool fix_k3 = true;  // as for the chessboard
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

/// Calibrates from images of a tag board. Throws ArError for images of
/// different sizes, a board whose tags are not in one plane or repeat an id,
/// or when fewer than 3 images show min_tags of its tags.
CalibrationResult calibrate_tag_board(const std::vector<cv::Mat>& images, const std::vector<std::string>& names,
                                      const TagBoardSpec& spec);

/// A chessboard image (8-bit gray) with `spec`'s inner corners, `pixels` per
/// square and a white margin of one square: the texture the tests and the
/// synthetic camera draw.
cv::Mat chessboard_texture(const ChessboardSpec& spec, int pixels_per_square);

}  // namespace c3d::ar
