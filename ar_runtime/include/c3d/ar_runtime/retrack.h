#pragma once
// Re-tracking an old AR session (`c3d-ar retrack`): its journaled ar_frame
// detections run again through the current tracker, with the rig and camera
// of its header or newer ones (a corrected tip offset, a better calibration),
// into a new journal that can itself be re-tracked, replayed and graded.
// The window's pen button comes from the old pen0 samples
// (window_button_recovery.h). Nothing is timed: no ar_latency records.
#include <optional>
#include <string>

#include "c3d/ar_runtime/ar_runner.h"
#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/core/construction.h"
#include "c3d/core/journal/records.h"

namespace c3d::ar {

struct RetrackOptions {
  std::optional<Rig> rig;             // instead of the old header's
  std::optional<CameraModel> camera;  // instead of the old header's
  /// Instead of the old header's "tracker" settings (tracker_settings.h;
  /// the defaults for a journal whose header has none).
  std::optional<TrackerOptions> tracker;
  /// Instead of the header's settings, this runtime's defaults (a tracker
  /// that got better) but for the header's static_camera and filter, which
  /// describe the classroom's setup.
  bool current_settings = false;
  /// Set on top of those: a table camera, the One Euro filters on or off.
  std::optional<bool> static_camera, filter;
  ArSessionOptions session;
  /// The class key: the new journal's chain is HMAC-SHA256 under it (signed,
  /// as `c3d-ar run --key-file` signs). The old journal must then be signed
  /// under the same key and verify intact: a re-track never signs what the
  /// key did not. Its provenance (place, start time, student) is carried
  /// over with this program as the recorder.
  std::optional<std::string> key;
};

/// The tracker settings a re-track uses: options.tracker, else the old
/// header's "tracker" (with current_settings: only its static_camera and
/// filter), else the defaults; then static_camera and filter.
/// Throws ArError for a malformed "tracker" field.
TrackerOptions retrack_tracker_options(const journal::SessionHeader& old_header, const RetrackOptions& options,
                                       const std::string& old_path);

/// The header field that says where a journal was re-tracked from:
/// {"from": OLD (as given), "from_final_hash": the old journal's last
/// recorded state hash (null without commands), "static_camera", "filter"}.
/// The new header's "tracker" holds the settings it was re-tracked with, and
/// the old header's "detector" block (absent if the old header had none):
/// a re-track detects nothing.
inline constexpr const char* kRetrackHeaderKey = "retrack";

/// Re-tracks `old_path` into the new journal `new_path` (never overwritten),
/// building the construction in `construction`. Throws ArError naming the
/// file (and the record index) for a missing file, a journal not written by
/// c3d-ar or without ar_frame records, a malformed record, an existing output,
/// and (with options.key) an old journal not signed intact under that key.
/// Everything is checked before the new journal is created.
RunSummary retrack_journal(const std::string& old_path, const std::string& new_path, const RetrackOptions& options,
                           Construction& construction);

}  // namespace c3d::ar
