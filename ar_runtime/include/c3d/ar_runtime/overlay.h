#pragma once
// The AR overlay: the construction, the users' pens and PIPs (menus, help,
// status) drawn by the simulator's renderer from the camera's pose with the
// calibrated intrinsics, composited over the camera frame. A camera with lens
// distortion has its frame undistorted first, so that the drawing (an ideal
// pinhole) lines up with it.
#include <memory>
#include <optional>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/display_prediction.h"
#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/sim/render/camera.h"
#include "c3d/sim/render/construction_scene.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::ar {

struct OverlayOptions {
  sim::render::Backend backend = sim::render::Backend::OSMesa;
  int msaa_samples = 1;    // 4 doubles the overlay's cost (docs/benchmarks.md); live latency first
  bool grid = false;       // the real desk is in the picture
  bool labels = true;
  int64_t viewer = 0;      // whose HMD the camera is (its HMD is not drawn)
};

/// The renderer's camera for an OpenCV camera pose (x right, y down, z forward).
sim::render::Camera render_camera(const CameraModel& camera, const Eigen::Isometry3d& world_from_camera);
/// The renderer's pinhole intrinsics of a calibrated camera (distortion is removed before drawing).
sim::render::Intrinsics render_intrinsics(const CameraModel& camera);

class Overlay {
 public:
  /// Throws sim::render::RenderError if the backend cannot be created.
  explicit Overlay(const CameraModel& camera, OverlayOptions options = {});
  ~Overlay();

  /// The frame (BGR, the camera's size) with the scene drawn over it from
  /// `world_from_camera`; without a pose (the board not seen) the frame
  /// (undistorted) with nothing drawn.
  cv::Mat compose(const cv::Mat& frame, const std::optional<Eigen::Isometry3d>& world_from_camera,
                  const Construction& construction, const interaction::InteractionLayer& layer);
  /// The same drawn with the poses predicted for the moment the frame is
  /// shown (display_prediction.h): the camera's, and each user's pen and PIP
  /// where `poses` has them instead of the layer's last samples.
  cv::Mat compose(const cv::Mat& frame, const DisplayPoses& poses, const Construction& construction,
                  const interaction::InteractionLayer& layer);
  /// Desktop mode: the scene from a renderer camera over the clear colour.
  cv::Mat render(const sim::render::Camera& camera, const Construction& construction,
                 const interaction::InteractionLayer& layer);

 private:
  sim::render::DisplayState display(const interaction::InteractionLayer& layer) const;
  cv::Mat draw(const cv::Mat& frame, const std::optional<Eigen::Isometry3d>& world_from_camera,
               const sim::render::DisplayState& display, const Construction& construction);

  CameraModel camera_;
  OverlayOptions options_;
  std::unique_ptr<sim::render::Renderer> renderer_;
  sim::render::ConstructionSceneBuilder builder_;
  cv::Mat map1_, map2_;  // undistortion maps
};

}  // namespace c3d::ar
