#include "c3d/ar_runtime/synthetic_camera.h"

#include "c3d/ar_runtime/overlay.h"
#include "c3d/core/interaction/pose.h"
#include "c3d/sim/render/opencv_image.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::ar {

Eigen::Isometry3d camera_looking_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Vec3::UnitY());
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

SyntheticCamera::SyntheticCamera(const Rig& rig, const CameraModel& camera, SyntheticCameraOptions options)
    : rig_(rig), camera_(camera), options_(options), scene_(rig) {
  if (options_.backend == SyntheticBackend::Renderer) {
    sim::render::RendererOptions ro;
    ro.msaa_samples = 4;
    renderer_ = sim::render::make_renderer(sim::render::Backend::OSMesa, ro);
  }
  current_camera_ = options_.world_from_camera;
}

SyntheticCamera::~SyntheticCamera() = default;

std::vector<TexturedQuad> SyntheticCamera::quads(const std::map<std::string, Eigen::Isometry3d>& poses,
                                                 const std::set<std::string>& pressed) const {
  std::vector<TexturedQuad> out;
  if (options_.draw_pip_panels) {
    // The panel first, so that the tags are drawn over it.
    static const cv::Mat white(4, 4, CV_8UC1, cv::Scalar(235));
    for (const auto& [name, pose] : poses) {
      const auto dn = interaction::parse_device_name(name);
      if (!dn || dn->type != interaction::DeviceType::Pip || !rig_.device(name)) continue;
      // 1 mm behind the tags' plane, so that the tags win the depth test.
      const double hx = 0.17, hy = 0.12, z = -0.001;
      out.push_back({white, {pose * Vec3(-hx, hy, z), pose * Vec3(hx, hy, z), pose * Vec3(hx, -hy, z),
                             pose * Vec3(-hx, -hy, z)}});
    }
  }
  for (auto& q : scene_.quads(poses, pressed)) out.push_back(std::move(q));
  return out;
}

cv::Mat SyntheticCamera::frame(const std::map<std::string, Eigen::Isometry3d>& world_from_device,
                               const std::set<std::string>& pressed) {
  const auto qs = quads(world_from_device, pressed);
  if (options_.backend == SyntheticBackend::Painter) {
    PaintOptions po;
    po.background = options_.desk_bgr;
    return paint_quads(camera_, current_camera_.inverse(), qs, po);
  }
  sim::render::Scene scene;
  const cv::Scalar& d = options_.desk_bgr;
  scene.clear_color = {static_cast<float>(d[2] / 255.0), static_cast<float>(d[1] / 255.0),
                       static_cast<float>(d[0] / 255.0), 1.0f};
  for (const auto& q : qs) {
    sim::render::TexturedQuad rq;
    rq.corners = q.corners;
    rq.texture = std::make_shared<const sim::render::Image>(sim::render::image_from_mat(q.texture));
    rq.nearest = true;
    scene.quads.push_back(std::move(rq));
  }
  return sim::render::mat_from_image(renderer_->render(scene, render_camera(camera_, current_camera_)));
}

std::optional<Eigen::Isometry3d> SyntheticCamera::camera_pose_at(const DeviceTrajectory& session, double t) const {
  if (!options_.follow_device) return options_.world_from_camera;
  const auto p = session.pose_at(*options_.follow_device, t);
  if (!p) return std::nullopt;
  // HMD convention (looking along -z, +y up) to OpenCV's camera frame.
  Eigen::Isometry3d c = *p;
  c.linear() = p->linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
  return c;
}

std::optional<cv::Mat> SyntheticCamera::frame_at(const DeviceTrajectory& session, double t) {
  const auto cam = camera_pose_at(session, t);
  if (!cam) return std::nullopt;
  current_camera_ = *cam;
  std::map<std::string, Eigen::Isometry3d> poses;
  std::set<std::string> pressed;
  for (const auto& d : rig_.devices) {
    if (const auto p = session.pose_at(d.name, t)) poses[d.name] = *p;
    if (session.buttons_at(d.name, t) & 1) pressed.insert(d.name);
  }
  return frame(poses, pressed);
}

}  // namespace c3d::ar
