#pragma once
// A calibrated camera: OpenCV's pinhole model with its 5-coefficient
// distortion (k1 k2 p1 p2 k3), and the camera file of shared/spec/rig.md
// (OpenCV FileStorage YAML: image_width, image_height, camera_matrix,
// distortion_coefficients, and avg_reprojection_error when calibrated).
#include <array>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

namespace c3d::ar {

struct CameraModel {
  int width = 0, height = 0;               // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;   // pixels, OpenCV convention (pixel centres at integers)
  std::array<double, 5> distortion{};      // k1 k2 p1 p2 k3
  std::optional<double> avg_reprojection_error;  // pixels, from calibration

  /// An ideal camera with no distortion.
  static CameraModel pinhole(int width, int height, double fx, double fy, double cx, double cy);
  /// An ideal camera with the given horizontal field of view (degrees), principal point at the centre.
  static CameraModel from_fov(int width, int height, double horizontal_fov_deg);

  cv::Matx33d camera_matrix() const;
  cv::Mat distortion_mat() const;  // 1x5 CV_64F
  bool has_distortion() const;
  /// Same camera for images scaled by `s` (a resized capture).
  CameraModel scaled(double s) const;
  /// The header form journaled with a session.
  nlohmann::ordered_json to_json() const;
};

/// The header form (CameraModel::to_json) read back, as a journal's header
/// holds it; throws ArError naming `source` and the bad entry.
CameraModel camera_from_json(const nlohmann::ordered_json& j, const std::string& source);
/// Reads a camera file; throws ArError naming the file and the missing or bad entry.
CameraModel read_camera_file(const std::string& path);
/// Writes one (with avg_reprojection_error if present); throws ArError if it cannot.
void write_camera_file(const std::string& path, const CameraModel& camera);

}  // namespace c3d::ar
