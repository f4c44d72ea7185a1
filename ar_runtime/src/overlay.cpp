#include "c3d/ar_runtime/overlay.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "c3d/core/interaction/pose.h"
#include "c3d/sim/render/opencv_image.h"

namespace c3d::ar {

sim::render::Intrinsics render_intrinsics(const CameraModel& camera) {
  sim::render::Intrinsics in;
  in.fx = camera.fx;
  in.fy = camera.fy;
  in.cx = camera.cx;
  in.cy = camera.cy;
  in.width = camera.width;
  in.height = camera.height;
  return in;
}

sim::render::Camera render_camera(const CameraModel& camera, const Eigen::Isometry3d& world_from_camera) {
  sim::render::Camera c;
  c.intrinsics = render_intrinsics(camera);
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  c.rotation = camera_from_world.linear();
  c.translation = camera_from_world.translation();
  return c;
}

Overlay::Overlay(const CameraModel& camera, OverlayOptions options) : camera_(camera), options_(options) {
  sim::render::RendererOptions ro;
  ro.msaa_samples = options.msaa_samples;
  renderer_ = sim::render::make_renderer(options.backend, ro);
  if (camera_.has_distortion()) {
    cv::initUndistortRectifyMap(cv::Mat(camera_.camera_matrix()), camera_.distortion_mat(), cv::Mat(),
                                cv::Mat(camera_.camera_matrix()), cv::Size(camera_.width, camera_.height),
                                CV_16SC2, map1_, map2_);
  }
}

Overlay::~Overlay() = default;

sim::render::DisplayState Overlay::display(const interaction::InteractionLayer& layer) const {
  sim::render::DisplayState d;
  for (int64_t u : layer.users()) d.users.push_back(layer.view(u));
  d.viewer = options_.viewer;
  d.options.grid = options_.grid;
  d.options.labels = options_.labels;
  d.options.hmds = false;
  return d;
}

cv::Mat Overlay::compose(const cv::Mat& frame, const std::optional<Eigen::Isometry3d>& world_from_camera,
                         const Construction& construction, const interaction::InteractionLayer& layer) {
  return draw(frame, world_from_camera, display(layer), construction);
}

cv::Mat Overlay::compose(const cv::Mat& frame, const DisplayPoses& poses, const Construction& construction,
                         const interaction::InteractionLayer& layer) {
  sim::render::DisplayState d = display(layer);
  auto pose_of = [&](interaction::DeviceType type, int64_t user) -> std::optional<interaction::Pose> {
    const auto it = poses.devices.find(interaction::device_name(type, user));
    if (it == poses.devices.end()) return std::nullopt;
    interaction::Pose p;
    p.position = it->second.translation();
    p.rotation = Eigen::Quaterniond(it->second.rotation()).normalized();
    return p;
  };
  for (auto& view : d.users) {
    if (view.pen) {
      if (auto p = pose_of(interaction::DeviceType::Pen, view.user)) view.pen = p;
    }
    if (view.pip) {
      if (auto p = pose_of(interaction::DeviceType::Pip, view.user)) view.pip = p;
    }
  }
  return draw(frame, poses.world_from_camera, d, construction);
}

cv::Mat Overlay::draw(const cv::Mat& frame, const std::optional<Eigen::Isometry3d>& world_from_camera,
                      const sim::render::DisplayState& display, const Construction& construction) {
  cv::Mat background = frame;
  if (background.channels() == 1) cv::cvtColor(background, background, cv::COLOR_GRAY2BGR);
  if (!map1_.empty()) {
    cv::Mat undistorted;
    cv::remap(background, undistorted, map1_, map2_, cv::INTER_LINEAR);
    background = undistorted;
  }
  if (!world_from_camera) return background.clone();
  sim::render::Scene scene = builder_.build(construction, display);
  scene.background = std::make_shared<const sim::render::Image>(sim::render::image_from_mat(background));
  return sim::render::mat_from_image(renderer_->render(scene, render_camera(camera_, *world_from_camera)));
}

cv::Mat Overlay::render(const sim::render::Camera& camera, const Construction& construction,
                        const interaction::InteractionLayer& layer) {
  sim::render::DisplayState d = display(layer);
  d.options.grid = true;
  return sim::render::mat_from_image(renderer_->render(builder_.build(construction, d), camera));
}

}  // namespace c3d::ar
