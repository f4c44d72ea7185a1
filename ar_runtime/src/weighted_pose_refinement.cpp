#include "c3d/ar_runtime/weighted_pose_refinement.h"

#include "camera_projector.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

namespace c3d::ar {

namespace {

cv::Matx22d normal_outer(const cv::Point2d& edge) {
  const double len = std::hypot(edge.x, edge.y);
  if (len <= 0) return cv::Matx22d::zeros();
  const cv::Vec2d n(-edge.y / len, edge.x / len);
  return len * (n * n.t());
}

struct Pose {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};

double weighted_cost(const WeightedCorners& c, const CameraProjector& proj, const Pose& T) {
  double cost = 0;
  for (std::size_t i = 0; i < c.object.size(); ++i) {
    const Eigen::Vector3d X(c.object[i].x, c.object[i].y, c.object[i].z);
    const Eigen::Vector2d r = proj.project(T.R * X + T.t) - Eigen::Vector2d(c.image[i].x, c.image[i].y);
    const cv::Matx22d& W = c.information[i];
    cost += r.x() * (W(0, 0) * r.x() + W(0, 1) * r.y()) + r.y() * (W(1, 0) * r.x() + W(1, 1) * r.y());
  }
  return cost;
}

/// The refinement itself, on T in place.
bool refine(const WeightedCorners& c, const CameraProjector& proj, Pose& T, int max_iterations) {
  double cost = weighted_cost(c, proj, T);
  if (!std::isfinite(cost)) return false;
  double lambda = 1e-3;
  bool improved = false;
  for (int it = 0; it < max_iterations; ++it) {
    // Normal equations of the weighted problem in the left perturbation
    // T <- exp(xi) T, xi = (omega, v): dP = omega x P + v.
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < c.object.size(); ++i) {
      const Eigen::Vector3d P = T.R * Eigen::Vector3d(c.object[i].x, c.object[i].y, c.object[i].z) + T.t;
      Eigen::Matrix<double, 2, 3> Jp;
      const Eigen::Vector2d r = proj.project(P, &Jp) - Eigen::Vector2d(c.image[i].x, c.image[i].y);
      Eigen::Matrix<double, 3, 6> dP;
      dP << 0, P.z(), -P.y(), 1, 0, 0,  //
          -P.z(), 0, P.x(), 0, 1, 0,    //
          P.y(), -P.x(), 0, 0, 0, 1;
      const Eigen::Matrix<double, 2, 6> J = Jp * dP;
      Eigen::Matrix2d W;
      W << c.information[i](0, 0), c.information[i](0, 1), c.information[i](1, 0), c.information[i](1, 1);
      const Eigen::Matrix<double, 6, 2> JtW = J.transpose() * W;
      H.noalias() += JtW * J;
      g.noalias() += JtW * r;
    }
    bool stepped = false;
    while (lambda < 1e8) {
      Eigen::Matrix<double, 6, 6> A = H;
      for (int d = 0; d < 6; ++d) A(d, d) *= 1 + lambda;
      const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
      if (ldlt.info() != Eigen::Success || !(A.diagonal().array() > 0).all()) {
        lambda *= 10;
        continue;
      }
      const Eigen::Matrix<double, 6, 1> step = ldlt.solve(-g);
      // A step below 1e-12 (radians, metres) changes nothing a tracker can see.
      if (!step.allFinite() || step.norm() < 1e-12) break;  // converged: stepped stays false
      const Eigen::Matrix3d dR = Eigen::AngleAxisd(step.head<3>().norm(), step.head<3>().norm() > 0
                                                                               ? Eigen::Vector3d(step.head<3>().normalized())
                                                                               : Eigen::Vector3d::UnitX())
                                     .toRotationMatrix();
      const Pose T2{dR * T.R, dR * T.t + step.tail<3>()};
      const double cost2 = weighted_cost(c, proj, T2);
      if (cost2 < cost) {
        const bool converged = cost - cost2 < 1e-10 * cost;
        T = T2;
        cost = cost2;
        lambda = std::max(lambda / 10, 1e-9);
        stepped = improved = true;
        if (converged) it = max_iterations;
        break;
      }
      lambda *= 10;
    }
    if (!stepped) break;
  }
  return improved;
}

}  // namespace

std::array<cv::Matx22d, 4> corner_information(const std::array<cv::Point2d, 4>& quad) {
  std::array<cv::Matx22d, 4> w;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d& prev = quad[(k + 3) % 4];
    const cv::Point2d& here = quad[k];
    const cv::Point2d& next = quad[(k + 1) % 4];
    w[k] = normal_outer(here - prev) + normal_outer(next - here);
  }
  return w;
}

bool refine_pose_weighted(const WeightedCorners& c, const CameraModel& camera, Eigen::Isometry3d& camera_from_object,
                          int max_iterations) {
  Pose T{camera_from_object.linear(), camera_from_object.translation()};
  if (!refine(c, CameraProjector(camera), T, max_iterations)) return false;
  camera_from_object.linear() = T.R;
  camera_from_object.translation() = T.t;
  return true;
}

bool refine_pose_weighted(const WeightedCorners& c, const cv::Matx33d& K, const cv::Mat& distortion, cv::Mat& rvec,
                          cv::Mat& tvec, int max_iterations) {
  Pose T;
  {
    cv::Mat R;
    cv::Rodrigues(rvec, R);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) T.R(i, j) = R.at<double>(i, j);
      T.t(i) = tvec.at<double>(i);
    }
  }
  if (!refine(c, CameraProjector(K, distortion), T, max_iterations)) return false;
  cv::Mat R(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R.at<double>(i, j) = T.R(i, j);
  cv::Rodrigues(R, rvec);
  tvec = (cv::Mat_<double>(3, 1) << T.t.x(), T.t.y(), T.t.z());
  return true;
}

}  // namespace c3d::ar
