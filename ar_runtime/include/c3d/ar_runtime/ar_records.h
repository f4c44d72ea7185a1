#pragma once
// The records the AR runtime adds to a session (session.md allows
// project-defined keys; the journal stores them as events, docs/ar.md lists
// them), and the session header it writes.
#include <string>
#include <vector>

#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/core/journal/records.h"

namespace c3d::ar {

/// Per frame, before its samples: {"frame", "tags": [TagDetection::to_json...]},
/// so that a newer tracker can re-run an old session from its detections.
inline constexpr const char* kFrameRecordKey = "ar_frame";
/// A rig lost, regained or first acquired: {"device", "state", "frame", "missed_frames"}.
inline constexpr const char* kTrackingRecordKey = "ar_tracking";
/// Per frame, after its overlay: {"frame", "track_ms", "layer_ms", "overlay_ms",
/// "total_ms"} from a real clock: never compared, never part of a hash.
inline constexpr const char* kLatencyRecordKey = "ar_latency";

journal::EventRecord frame_record(const TrackedFrame& f);
journal::EventRecord tracking_record(const TrackedFrame& f, const TrackingEvent& e);

/// The detections of an ar_frame record; throws ArError for a malformed one.
std::vector<TagDetection> detections_of(const journal::EventRecord& record);

/// Header fields {"program": "c3d-ar", "source",
/// "camera" (the calibration), "rig", "users": [0], "devices": [...]}, and
/// "tracker" (tracker_settings.h) when the session is tracked.
journal::SessionHeader ar_session_header(const Rig& rig, const CameraModel& camera, const std::string& source,
                                         const TrackerOptions* tracker = nullptr);

}  // namespace c3d::ar
