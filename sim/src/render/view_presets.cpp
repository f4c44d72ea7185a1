#include "c3d/sim/render/view_presets.h"

#include <algorithm>

#include "c3d/core/interaction/pip_layout.h"
#include "c3d/sim/render/construction_scene.h"

namespace c3d::sim::render {

Camera hmd_camera(const interaction::Pose& hmd, const Intrinsics& intrinsics) {
  Camera c = Camera::from_device_pose(hmd.position, hmd.rotation, intrinsics);
  c.near_clip = 0.02;
  c.far_clip = 200;
  return c;
}

View hmd_stereo_view(const interaction::Pose& hmd, const Intrinsics& per_eye, double eye_distance) {
  interaction::Pose left = hmd, right = hmd;
  left.position = hmd.to_world(Vec3(-0.5 * eye_distance, 0, 0));
  right.position = hmd.to_world(Vec3(0.5 * eye_distance, 0, 0));
  return View::side_by_side(hmd_camera(left, per_eye), hmd_camera(right, per_eye));
}

Camera pip_camera(const interaction::Pose& pip, const Intrinsics& intrinsics) {
  using interaction::PanelGeometry;
  const double margin = 1.08;
  const double distance = std::max(margin * PanelGeometry::kHalfHeight * intrinsics.fy / (0.5 * intrinsics.height),
                                   margin * PanelGeometry::kHalfWidth * intrinsics.fx / (0.5 * intrinsics.width));
  Camera c = Camera::look_at(pip.to_world(Vec3(0, 0, distance)), pip.position, pip.axis(1), intrinsics);
  c.near_clip = 0.01;
  c.far_clip = 100;
  return c;
}

Camera observer_camera(const BBox& bounds, const Intrinsics& intrinsics, double time,
                       double degrees_per_second, double azimuth, double elevation) {
  return frame_bounds(bounds, intrinsics, azimuth + degrees_per_second * time, elevation);
}

}  // namespace c3d::sim::render
