#pragma once
// Shared pieces of the AR runtime's tests: a rig like shared/spec/rig.md's
// example, a 640x480 camera, poses looking down at the desk, and frames
// painted by homography (quad_painter.h).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include <Eigen/Geometry>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/quad_painter.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/tag_scene.h"

namespace c3d::ar::test {

/// World board of four 8 cm tags, a pen with a top tag and a button marker,
/// a PIP with two tags.
inline Rig example_rig() {
  return parse_rig(nlohmann::ordered_json::parse(R"({
    "family": "tag36h11",
    "world": {"tags": [
      {"id": 0, "size": 0.08, "center": [-0.06, 0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 1, "size": 0.08, "center": [0.06, 0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 2, "size": 0.08, "center": [-0.06, -0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
      {"id": 3, "size": 0.08, "center": [0.06, -0.06, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]}]},
    "devices": {
      "pen0": {"tags": [{"id": 10, "size": 0.04, "center": [-0.07, 0.0, 0.005], "x": [1, 0, 0], "y": [0, 1, 0]}],
               "button": {"tag": 11, "size": 0.03, "center": [-0.125, 0.0, 0.005], "x": [1, 0, 0], "y": [0, 1, 0]}},
      "pip0": {"tags": [{"id": 30, "size": 0.05, "center": [-0.05, 0.0, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]},
                        {"id": 31, "size": 0.05, "center": [0.05, 0.0, 0.0], "x": [1, 0, 0], "y": [0, 1, 0]}]}
    },
    "camera_device": "hmd0"
  })"));
}

inline CameraModel test_camera(int width = 640, int height = 480) {
  return CameraModel::from_fov(width, height, 60.0).scaled(1.0);
}

/// A camera at `eye` looking at `target` (z up in the world), as world_from_camera
/// in OpenCV's camera frame (x right, y down, z forward).
inline Eigen::Isometry3d look_at(const Vec3& eye, const Vec3& target, const Vec3& up = Vec3::UnitZ()) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Vec3::UnitY());
  x.normalize();
  const Vec3 y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

inline Eigen::Isometry3d pose(const Vec3& p, double angle_deg = 0, const Vec3& axis = Vec3::UnitZ()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  T.translation() = p;
  return T;
}

inline double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

/// The frame a camera at world_from_camera sees of the rig with these device poses.
inline cv::Mat paint_rig(const TagScene& scene, const CameraModel& camera, const Eigen::Isometry3d& world_from_camera,
                         const std::map<std::string, Eigen::Isometry3d>& devices,
                         const std::set<std::string>& pressed = {}) {
  return paint_quads(camera, world_from_camera.inverse(), scene.quads(devices, pressed));
}

}  // namespace c3d::ar::test
