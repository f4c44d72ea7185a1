#pragma once
// One AR session: frames in; tracking; samples of the camera device (the HMD
// pose: video see-through), the pens and the PIPs in the world frame; the
// interaction layer's commands and UI events; and every record journaled
// through a sink in the order it happened:
//   ar_frame (detections), ar_tracking (changes), then each sample followed
//   by the commands and events it caused.
// The pen's button: its rig marker, or the key / mouse of the window (pen0).
// A pen lost while pressed is released at its last pose, so that a drag ends
// where the pen was last seen instead of jumping when it comes back.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/ar_runtime/frame_source.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/records.h"

namespace c3d::ar {

/// Where records go (a journal::Recorder, a vector in tests); may be empty.
using RecordSink = std::function<void(const journal::Record&)>;

/// The window's pen button (pen0): a held key or mouse button.
struct ButtonInput {
  bool key = false;
  bool mouse = false;
  bool pressed() const { return key || mouse; }
};

struct ArSessionOptions {
  interaction::InteractionOptions interaction;
  bool journal_detections = true;  // ar_frame records (needed to re-run the session)
  /// Commands built before the first frame (an exercise's given objects,
  /// exercise_start.h), journaled at t = 0 as the first commands; the
  /// layer's commands count on from them.
  std::vector<nlohmann::ordered_json> given;
};

struct FrameOutcome {
  TrackedFrame tracked;
  std::vector<journal::Sample> samples;  // as fed to the layer, in order
  interaction::LayerOutput layer;        // its commands and events
};

/// The sample of a device at pose `world_from_device` (session.md's device
/// frames). For the camera device: `world_from_camera` in OpenCV's camera
/// frame (z forward, y down) becomes the HMD convention (looking along -z, +y up).
journal::Sample device_sample(const std::string& device, const Eigen::Isometry3d& world_from_device, double t,
                              int64_t buttons = 0);
journal::Sample camera_sample(const std::string& device, const Eigen::Isometry3d& world_from_camera, double t);

class ArSession {
 public:
  ArSession(RigTracker& tracker, Construction& construction, RecordSink sink = {}, ArSessionOptions options = {});

  /// Tracks a frame and feeds its samples to the layer.
  FrameOutcome process_frame(const Frame& frame, const ButtonInput& buttons = {});
  /// The same from recorded detections (re-running a session).
  FrameOutcome process_detections(std::vector<TagDetection> detections, int64_t index, double t,
                                  const ButtonInput& buttons = {});
  /// Desktop mode: a key drives pen0/pip0/hmd0 (core's DesktopRig); its
  /// samples, commands and events are journaled like tracked ones.
  interaction::LayerOutput process_key(const interaction::KeyEvent& key);
  /// Journals a record the caller made (ar_latency).
  void record(const journal::Record& r);

  interaction::InteractionLayer& layer() { return layer_; }
  const RigTracker& tracker() const { return tracker_; }

 private:
  FrameOutcome finish(TrackedFrame tracked, const ButtonInput& buttons);
  void feed(const journal::Sample& s, FrameOutcome& out);
  void journal_output(const interaction::LayerOutput& o);

  RigTracker& tracker_;
  Construction& construction_;
  RecordSink sink_;
  ArSessionOptions options_;
  interaction::InteractionLayer layer_;
  std::map<std::string, journal::Sample> last_;  // last sample of each device
};

}  // namespace c3d::ar
