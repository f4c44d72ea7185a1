#pragma once
// The views of the simulator: an HMD wearer's (mono, or stereo side by side
// with a set eye distance), and an observer's (fixed, or orbiting the scene).
#include "c3d/core/bbox.h"
#include "c3d/core/interaction/pose.h"
#include "c3d/sim/render/renderer.h"

namespace c3d::sim::render {

/// The HMD's camera (session.md: it looks along its -z, +y up).
Camera hmd_camera(const interaction::Pose& hmd, const Intrinsics& intrinsics);
/// Both eyes side by side (left eye on the left), each eye at ∓eye_distance/2
/// along the HMD's x axis, looking parallel; `per_eye` is one eye's intrinsics.
View hmd_stereo_view(const interaction::Pose& hmd, const Intrinsics& per_eye, double eye_distance = 0.064);
/// Looking straight at a PIP's writing side, its y axis up in the image, from
/// the distance at which the panel fills the image with a small margin: the
/// panel with its menus, help note and status line (and the pen over it).
Camera pip_camera(const interaction::Pose& pip, const Intrinsics& intrinsics);
/// An observer circling the box's centre at `degrees_per_second` (0: fixed),
/// starting from the framing of frame_bounds (construction_scene.h).
Camera observer_camera(const BBox& bounds, const Intrinsics& intrinsics, double time = 0,
                       double degrees_per_second = 0, double azimuth_degrees = -30,
                       double elevation_degrees = 25);

}  // namespace c3d::sim::render
