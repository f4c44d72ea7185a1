#include "c3d/sim/render/camera.h"

#include <cmath>
#include <numbers>

#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render {

Intrinsics Intrinsics::from_vertical_fov(double fov_degrees, int width, int height) {
  const double f = 0.5 * height / std::tan(0.5 * fov_degrees * std::numbers::pi / 180.0);
  return {f, f, 0.5 * (width - 1), 0.5 * (height - 1), width, height};
}

Camera Camera::look_at(const Vec3& eye, const Vec3& target, const Vec3& up,
                       const Intrinsics& intrinsics) {
  Vec3 z = target - eye;
  if (z.norm() < 1e-12) z = Vec3(0, 1, 0);
  z.normalize();
  Vec3 x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(std::abs(z.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(0, 1, 0));
  x.normalize();
  const Vec3 y = z.cross(x);  // image down
  Camera cam;
  cam.intrinsics = intrinsics;
  cam.rotation.row(0) = x.transpose();
  cam.rotation.row(1) = y.transpose();
  cam.rotation.row(2) = z.transpose();
  cam.translation = -(cam.rotation * eye);
  return cam;
}

Camera Camera::from_device_pose(const Vec3& position, const Eigen::Quaterniond& rotation,
                                const Intrinsics& intrinsics) {
  // Device axes in the world; the camera's x = device x, y = -device y, z = -device z.
  const Eigen::Matrix3d device_to_world = rotation.normalized().toRotationMatrix();
  Eigen::Matrix3d camera_to_world;
  camera_to_world.col(0) = device_to_world.col(0);
  camera_to_world.col(1) = -device_to_world.col(1);
  camera_to_world.col(2) = -device_to_world.col(2);
  Camera cam;
  cam.intrinsics = intrinsics;
  cam.rotation = camera_to_world.transpose();
  cam.translation = -(cam.rotation * position);
  return cam;
}

Vec3 Camera::position() const { return -(rotation.transpose() * translation); }
Vec3 Camera::forward() const { return rotation.row(2).transpose(); }

bool Camera::project(const Vec3& world, Vec2& pixel) const {
  const Vec3 p = to_camera(world);
  if (p.z() < near_clip) return false;
  pixel = {intrinsics.fx * p.x() / p.z() + intrinsics.cx, intrinsics.fy * p.y() / p.z() + intrinsics.cy};
  return true;
}

View View::single(const Camera& camera) {
  return {camera.intrinsics.width, camera.intrinsics.height, {Viewport{0, 0, camera}}};
}

View View::side_by_side(const Camera& left, const Camera& right) {
  return {left.intrinsics.width + right.intrinsics.width,
          std::max(left.intrinsics.height, right.intrinsics.height),
          {Viewport{0, 0, left}, Viewport{left.intrinsics.width, 0, right}}};
}

}  // namespace c3d::sim::render
