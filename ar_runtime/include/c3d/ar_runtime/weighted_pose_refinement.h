#pragma once
// Levenberg-Marquardt refinement of a camera-from-object pose that weighs
// each tag corner by how well the detector can locate it. The detector finds
// a corner as the intersection of two fitted edge lines; a line fitted to an
// edge L pixels long is placed to within a variance proportional to 1/L
// across the edge, at its ends too. So a corner's information is
//   W = L1 n1 n1^T + L2 n2 n2^T
// (n: the edges' unit normals in the image), and a tag seen at a grazing
// angle, whose short edges are few pixels long, counts for less across them,
// instead of as much as a tag seen face on (OpenCV's solvePnPRefineLM
// weighs every coordinate alike).
#include <array>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"

namespace c3d::ar {

struct WeightedCorners {
  std::vector<cv::Point3d> object;       // object frame
  std::vector<cv::Point2d> image;        // detected, same order
  std::vector<cv::Matx22d> information;  // one per point, symmetric positive semi-definite
};

/// The information matrices of one tag's four detected corners (see above;
/// in pixels: an edge L pixels long adds L n n^T). Corners in quad order.
std::array<cv::Matx22d, 4> corner_information(const std::array<cv::Point2d, 4>& quad);

/// Refines rvec/tvec (CV_64F 3x1, in place) by minimising the weighted
/// squared reprojection error; returns false (leaving them) if no step
/// lowered the error.
bool refine_pose_weighted(const WeightedCorners& c, const cv::Matx33d& K, const cv::Mat& distortion, cv::Mat& rvec,
                          cv::Mat& tvec, int max_iterations = 30);
/// The same on an isometry, with the camera's own model (what the rig pose
/// calls every frame, without OpenCV's matrices).
bool refine_pose_weighted(const WeightedCorners& c, const CameraModel& camera, Eigen::Isometry3d& camera_from_object,
                          int max_iterations = 30);

}  // namespace c3d::ar
