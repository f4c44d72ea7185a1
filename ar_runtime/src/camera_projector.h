#pragma once
// OpenCV's camera model (pinhole, then k1 k2 p1 p2 k3 distortion) for one
// point, with its derivative: what the rig pose evaluates dozens of times per
// frame, where cv::projectPoints spends microseconds per call on wrapping.
// The same formulas as OpenCV's (test_ar_weighted_refinement checks the
// refinement against cv::projectPoints through a strongly distorted lens).
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"

namespace c3d::ar {

struct CameraProjector {
  double fx, fy, cx, cy, k1, k2, p1, p2, k3;
  CameraProjector(const cv::Matx33d& K, const cv::Mat& d)
      : fx(K(0, 0)), fy(K(1, 1)), cx(K(0, 2)), cy(K(1, 2)),
        k1(d.empty() ? 0 : d.at<double>(0)), k2(d.empty() ? 0 : d.at<double>(1)), p1(d.empty() ? 0 : d.at<double>(2)),
        p2(d.empty() ? 0 : d.at<double>(3)), k3(d.total() > 4 ? d.at<double>(4) : 0) {}
  explicit CameraProjector(const CameraModel& c)
      : fx(c.fx), fy(c.fy), cx(c.cx), cy(c.cy), k1(c.distortion[0]), k2(c.distortion[1]), p1(c.distortion[2]),
        p2(c.distortion[3]), k3(c.distortion[4]) {}

  /// The pixel of camera-frame point P, and d(pixel)/dP if J is given.
  Eigen::Vector2d project(const Eigen::Vector3d& P, Eigen::Matrix<double, 2, 3>* J = nullptr) const {
    const double iz = 1.0 / P.z(), x = P.x() * iz, y = P.y() * iz;
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    if (J) {
      const double dradial_dr2 = k1 + r2 * (2 * k2 + 3 * k3 * r2);
      Eigen::Matrix2d D;  // d(xd, yd) / d(x, y)
      D(0, 0) = radial + 2 * x * x * dradial_dr2 + 2 * p1 * y + 6 * p2 * x;
      D(0, 1) = 2 * x * y * dradial_dr2 + 2 * p1 * x + 2 * p2 * y;
      D(1, 0) = 2 * x * y * dradial_dr2 + 2 * p1 * x + 2 * p2 * y;
      D(1, 1) = radial + 2 * y * y * dradial_dr2 + 6 * p1 * y + 2 * p2 * x;
      Eigen::Matrix<double, 2, 3> N;  // d(x, y) / dP
      N << iz, 0, -x * iz, 0, iz, -y * iz;
      *J = Eigen::DiagonalMatrix<double, 2>(fx, fy) * D * N;
    }
    return {fx * xd + cx, fy * yd + cy};
  }
};

}  // namespace c3d::ar
