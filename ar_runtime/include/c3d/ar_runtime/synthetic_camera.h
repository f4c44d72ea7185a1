#pragma once
// The closed loop without hardware: a camera filming a synthetic session.
// Every frame shows the rig's world board, and each device's tags at the
// device's pose at the frame's time (and its button marker while its button
// is down), drawn as textured quads by the simulator's renderer (OSMesa) or,
// as an independent reference, by homography (quad_painter.h). The camera is
// fixed on the table, or rides on a device of the session (its HMD).
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/device_trajectory.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/tag_scene.h"

namespace c3d::sim::render {
class Renderer;
}

namespace c3d::ar {

enum class SyntheticBackend { Renderer, Painter };

struct SyntheticCameraOptions {
  SyntheticBackend backend = SyntheticBackend::Renderer;
  /// The fixed camera (OpenCV frame: x right, y down, z forward), unless
  /// `follow_device` names a device whose pose (HMD convention) carries it.
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  std::optional<std::string> follow_device;
  cv::Scalar desk_bgr{70, 80, 90};  // the background
  /// White panels behind each PIP's tags (devices named pip<N>): 34 x 24 cm.
  bool draw_pip_panels = true;
};

/// A camera at `eye` looking at `target`, `up` (the world's z by default)
/// pointing up in the image: world_from_camera in OpenCV's camera frame
/// (x right, y down, z forward). Looking along `up`, the world's y stands in.
Eigen::Isometry3d camera_looking_at(const Vec3& eye, const Vec3& target, const Vec3& up = Vec3::UnitZ());

class SyntheticCamera {
 public:
  /// Throws sim::render::RenderError if the renderer cannot be created.
  SyntheticCamera(const Rig& rig, const CameraModel& camera, SyntheticCameraOptions options = {});
  ~SyntheticCamera();

  /// The frame for these device poses; `pressed` devices show their button marker.
  cv::Mat frame(const std::map<std::string, Eigen::Isometry3d>& world_from_device,
                const std::set<std::string>& pressed = {});
  /// The frame of a session at time t; nullopt if a followed device has no pose then.
  std::optional<cv::Mat> frame_at(const DeviceTrajectory& session, double t);
  /// The camera's pose for a session at t (OpenCV camera frame).
  std::optional<Eigen::Isometry3d> camera_pose_at(const DeviceTrajectory& session, double t) const;

 private:
  std::vector<TexturedQuad> quads(const std::map<std::string, Eigen::Isometry3d>& poses,
                                  const std::set<std::string>& pressed) const;
  Rig rig_;
  CameraModel camera_;
  SyntheticCameraOptions options_;
  TagScene scene_;
  std::unique_ptr<sim::render::Renderer> renderer_;
  Eigen::Isometry3d current_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace c3d::ar
