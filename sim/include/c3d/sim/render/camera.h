#pragma once
// A pinhole camera in OpenCV's conventions, so that the AR runtime can pass a
// calibrated camera as it is: intrinsics fx, fy, cx, cy in pixels of an image
// of `width` x `height` (pixel centres at integer coordinates, x right, y down)
// and the pose world -> camera, p_cam = rotation * p_world + translation, with
// the camera looking along its +z, x right, y down. No lens distortion: give
// an undistorted background image, or accept the residual.
//
// The HMD of session.md looks along its device -z with +y up (an OpenGL
// camera); from_device_pose converts that convention.
#include <Eigen/Geometry>

#include "c3d/core/vec.h"

namespace c3d::sim::render {

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  int width = 0, height = 0;              // pixels
  /// Square pixels, principal point at the image centre ((w-1)/2, (h-1)/2),
  /// vertical field of view in degrees.
  static Intrinsics from_vertical_fov(double fov_degrees, int width, int height);
};

struct Camera {
  Intrinsics intrinsics;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world -> camera
  Vec3 translation = Vec3::Zero();                          // world -> camera
  double near_clip = 0.01, far_clip = 100.0;                // metres along the view axis

  /// Camera at `eye` looking at `target`, `up` pointing up in the image.
  static Camera look_at(const Vec3& eye, const Vec3& target, const Vec3& up,
                        const Intrinsics& intrinsics);
  /// Camera of a device whose pose (device -> world: position, rotation)
  /// follows session.md's HMD convention: it looks along device -z, +y up.
  static Camera from_device_pose(const Vec3& position, const Eigen::Quaterniond& rotation,
                                 const Intrinsics& intrinsics);

  /// Camera centre in the world.
  Vec3 position() const;
  /// Unit viewing direction (camera +z) in the world.
  Vec3 forward() const;
  /// A world point in camera coordinates.
  Vec3 to_camera(const Vec3& world) const { return rotation * world + translation; }
  /// Pixel coordinates (OpenCV convention) of a world point; false when it
  /// lies behind the near plane.
  bool project(const Vec3& world, Vec2& pixel) const;
};

}  // namespace c3d::sim::render
