#pragma once
// Internal: the OpenCV-convention camera (camera.h) as OpenGL matrices. GL's
// eye space has y up and looks along -z, so the view matrix flips y and z of
// the camera frame; the projection maps OpenCV pixel coordinates (centres at
// integers, y down) to GL window coordinates (centres at half integers, y up;
// the backend flips the rows when reading back).
#include <Eigen/Core>

#include "c3d/sim/render/camera.h"

namespace c3d::sim::render::detail {

/// World -> GL eye.
Eigen::Matrix4f gl_view_matrix(const Camera& camera);
/// GL eye -> clip for the camera's intrinsics and clipping range.
Eigen::Matrix4f gl_projection_matrix(const Camera& camera);

}  // namespace c3d::sim::render::detail
