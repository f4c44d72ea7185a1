#include "c3d/ar_runtime/weighted_pose_refinement.h"

#include <cmath>

#include <opencv2/calib3d.hpp>

namespace c3d::ar {

namespace {

cv::Matx22d normal_outer(const cv::Point2d& edge) {
  const double len = std::hypot(edge.x, edge.y);
  if (len <= 0) return cv::Matx22d::zeros();
  const cv::Vec2d n(-edge.y / len, edge.x / len);
  return len * (n * n.t());
}

double weighted_cost(const WeightedCorners& c, const std::vector<cv::Point2d>& projected) {
  double cost = 0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const cv::Vec2d r(projected[i].x - c.image[i].x, projected[i].y - c.image[i].y);
    cost += r.dot(c.information[i] * r);
  }
  return cost;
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

bool refine_pose_weighted(const WeightedCorners& c, const cv::Matx33d& K, const cv::Mat& distortion, cv::Mat& rvec,
                          cv::Mat& tvec, int max_iterations) {
  std::vector<cv::Point2d> projected;
  cv::Mat jacobian;
  cv::projectPoints(c.object, rvec, tvec, cv::Mat(K), distortion, projected, jacobian);
  double cost = weighted_cost(c, projected);
  double lambda = 1e-3;
  bool improved = false;
  for (int it = 0; it < max_iterations; ++it) {
    // Normal equations of the weighted problem: H = J^T W J, g = J^T W r.
    cv::Matx66d H = cv::Matx66d::zeros();
    cv::Vec6d g = cv::Vec6d::all(0);
    for (std::size_t i = 0; i < projected.size(); ++i) {
      cv::Matx<double, 2, 6> J;
      for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 6; ++col) J(row, col) = jacobian.at<double>(static_cast<int>(2 * i) + row, col);
      const cv::Vec2d r(projected[i].x - c.image[i].x, projected[i].y - c.image[i].y);
      const cv::Matx<double, 6, 2> JtW = J.t() * c.information[i];
      H += JtW * J;
      g += JtW * r;
    }
    bool stepped = false;
    while (lambda < 1e8) {
      cv::Matx66d A = H;
      for (int d = 0; d < 6; ++d) A(d, d) *= 1 + lambda;
      cv::Vec6d step;
      if (!cv::solve(A, -g, step, cv::DECOMP_CHOLESKY)) {
        lambda *= 10;
        continue;
      }
      // A step below 1e-12 (radians, metres) changes nothing a tracker can see.
      if (cv::norm(step) < 1e-12) return improved;
      cv::Mat r2 = rvec.clone(), t2 = tvec.clone();
      for (int d = 0; d < 3; ++d) {
        r2.at<double>(d) += step[d];
        t2.at<double>(d) += step[3 + d];
      }
      std::vector<cv::Point2d> p2;
      cv::projectPoints(c.object, r2, t2, cv::Mat(K), distortion, p2);
      const double cost2 = weighted_cost(c, p2);
      if (cost2 < cost) {
        const bool converged = cost - cost2 < 1e-10 * cost;
        rvec = r2;
        tvec = t2;
        cost = cost2;
        lambda = std::max(lambda / 10, 1e-9);
        stepped = improved = true;
        if (converged) return true;
        cv::projectPoints(c.object, rvec, tvec, cv::Mat(K), distortion, projected, jacobian);
        break;
      }
      lambda *= 10;
    }
    if (!stepped) break;
  }
  return improved;
}

}  // namespace c3d::ar
