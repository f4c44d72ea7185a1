#include "c3d/ar_runtime/ar_records.h"

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tracker_settings.h"

namespace c3d::ar {

journal::EventRecord frame_record(const TrackedFrame& f) {
  nlohmann::ordered_json data;
  data["frame"] = f.index;
  auto tags = nlohmann::ordered_json::array();
  for (const auto& d : f.detections) tags.push_back(d.to_json());
  data["tags"] = tags;
  return {f.t, kFrameRecordKey, data};
}

journal::EventRecord tracking_record(const TrackedFrame& f, const TrackingEvent& e) {
  nlohmann::ordered_json data;
  data["device"] = e.device;
  data["state"] = e.state;
  data["frame"] = f.index;
  data["missed_frames"] = e.missed_frames;
  return {f.t, kTrackingRecordKey, data};
}

std::vector<TagDetection> detections_of(const journal::EventRecord& record) {
  if (record.key != kFrameRecordKey) throw ArError("record '" + record.key + "' is not an ar_frame record");
  if (!record.data.is_object() || !record.data.contains("tags") || !record.data["tags"].is_array())
    throw ArError("ar_frame record at t = " + std::to_string(record.t) + " has no \"tags\" array");
  std::vector<TagDetection> out;
  for (const auto& j : record.data["tags"]) out.push_back(TagDetection::from_json(j));
  return out;
}

journal::SessionHeader ar_session_header(const Rig& rig, const CameraModel& camera, const std::string& source,
                                         const TrackerOptions* tracker) {
  journal::SessionHeader h;
  h.fields["program"] = "c3d-ar";
  h.fields["source"] = source;
  h.fields["camera"] = camera.to_json();
  h.fields["rig"] = rig.to_json();
  h.fields["users"] = {0};
  auto devices = nlohmann::ordered_json::array();
  devices.push_back(rig.camera_device);
  for (const auto& d : rig.devices) devices.push_back(d.name);
  h.fields["devices"] = devices;
  if (tracker) {
    TrackerOptions effective = *tracker;
    effective.detector.family = rig.family;  // what the tracker's detector uses (rig_tracker.h)
    h.fields["tracker"] = tracker_settings_to_json(effective);
  }
  return h;
}

}  // namespace c3d::ar
