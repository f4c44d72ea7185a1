#include "c3d/ar_runtime/display_prediction.h"

#include "c3d/ar_runtime/ar_error.h"

namespace c3d::ar {

DisplayPoses predict_display_poses(const RigTracker& tracker, const TrackedFrame& frame, double latency_s) {
  if (!(latency_s >= 0)) throw ArError("the display latency must be a time of at least 0 s");
  DisplayPoses out;
  const double shown = frame.t + latency_s;
  const bool predict = latency_s > 0;
  out.world_from_camera = frame.world_from_camera;
  // A static camera is held, and held poses do not move.
  if (predict && frame.world_from_camera && !tracker.options().static_camera)
    if (auto p = tracker.predict(tracker.rig().camera_device, shown)) out.world_from_camera = *p;
  for (const auto& d : frame.devices) {
    out.devices[d.device] = d.world_from_device;
    if (!predict) continue;
    if (auto p = tracker.predict(d.device, shown)) out.devices[d.device] = *p;
  }
  return out;
}

}  // namespace c3d::ar
