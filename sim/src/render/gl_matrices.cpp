#include "gl_matrices.h"

namespace c3d::sim::render::detail {

Eigen::Matrix4f gl_view_matrix(const Camera& camera) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = camera.rotation;
  m.topRightCorner<3, 1>() = camera.translation;
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  return (flip * m).cast<float>();
}

Eigen::Matrix4f gl_projection_matrix(const Camera& camera) {
  const auto& k = camera.intrinsics;
  const double w = k.width, h = k.height, n = camera.near_clip, f = camera.far_clip;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx / w;
  p(0, 2) = 1.0 - 2.0 * (k.cx + 0.5) / w;
  p(1, 1) = 2.0 * k.fy / h;
  p(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

}  // namespace c3d::sim::render::detail
