#pragma once
// Paints textured planar quads (tags, boards) into a camera image by
// homography (cv::warpPerspective), supersampled. An ideal pinhole camera
// only (no distortion). It is the reference image source beside the
// simulator's OSMesa renderer: the tracker's tests and benchmark make their
// frames with it, and the synthetic camera can use either.
#include <array>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/core/vec.h"

namespace c3d::ar {

struct TexturedQuad {
  cv::Mat texture;  // 8-bit gray or BGR
  /// World positions of the texture's corners: top-left, top-right,
  /// bottom-right, bottom-left (the outer corners of the image's edge pixels).
  std::array<Vec3, 4> corners;
};

struct PaintOptions {
  int supersample = 3;               // rendered at this factor, then averaged down
  cv::Scalar background{90, 90, 90};  // BGR
  bool gray = false;                  // produce an 8-bit gray image instead of BGR
};

/// The quads as seen by `camera` at `camera_from_world` (OpenCV camera frame:
/// x right, y down, z forward), painted in order (later ones on top). A quad
/// with a corner behind the camera (z <= 1 cm) is skipped. `background`, if
/// given (camera's size), replaces the uniform background.
cv::Mat paint_quads(const CameraModel& camera, const Eigen::Isometry3d& camera_from_world,
                    const std::vector<TexturedQuad>& quads, const PaintOptions& options = {},
                    const cv::Mat& background = {});

}  // namespace c3d::ar
