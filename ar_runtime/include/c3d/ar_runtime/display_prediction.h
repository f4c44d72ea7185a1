#pragma once
// The poses an overlay draws when it is shown some time after its frame was
// taken (the camera-to-display latency, TrackerOptions::display_latency_s):
// each tracked device's and the moving camera's filtered pose carried forward
// by its motion model (RigTracker::predict: constant velocity and angular
// velocity from the filter's state) to the frame's time plus the latency.
// The journal keeps the filtered poses at the frame's time; only the drawing
// uses these. With no latency, or without the motion model (One Euro filters,
// no filter), they are the frame's own poses.
#include <map>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "c3d/ar_runtime/rig_tracker.h"

namespace c3d::ar {

struct DisplayPoses {
  /// The camera in the world (OpenCV camera frame), absent while the board is not tracked.
  std::optional<Eigen::Isometry3d> world_from_camera;
  /// world_from_device of each device tracked in the frame, by rig device name.
  std::map<std::string, Eigen::Isometry3d> devices;
};

/// The poses to draw `frame` (the tracker's last processed frame) with,
/// `latency_s` seconds (>= 0) after its time.
DisplayPoses predict_display_poses(const RigTracker& tracker, const TrackedFrame& frame, double latency_s);

}  // namespace c3d::ar
