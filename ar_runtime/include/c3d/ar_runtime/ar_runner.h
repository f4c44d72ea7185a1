#pragma once
// The loop behind `c3d-ar run`: frames from a source through the session
// (tracking, samples, interaction layer, journal) to the overlay, shown in a
// window or written as images or a video; or the desktop mode, where keys
// (the window's, or a key file's: key_source.h) drive pen and PIP. Per-frame
// latency (frame in -> overlay out) is measured with a real clock and
// journaled as ar_latency records,
// which nothing compares (--no-latency leaves them out, and then a run on a
// file journals the same bytes every time).
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/camera_model.h"
#include "c3d/ar_runtime/frame_source.h"
#include "c3d/ar_runtime/key_source.h"
#include "c3d/ar_runtime/overlay.h"
#include "c3d/ar_runtime/rig.h"
#include "c3d/ar_runtime/rig_tracker.h"
#include "c3d/core/journal/recording_provenance.h"

namespace c3d::ar {

struct RunOptions {
  std::string record;           // journal path (.sqlite); empty: none
  std::string camera_video;     // the camera frames as a video beside the journal; empty: none
  bool show = false;            // an OpenCV window
  std::string out_dir;          // overlay frames as PNG files; empty: none
  std::string video_out;        // overlay frames as a video; empty: none
  bool latency = true;          // journal ar_latency records
  int64_t max_frames = -1;      // stop after this many frames (-1: the whole source)
  double fps = 30;              // desktop mode's frame rate (session time of frame i: i/fps)
  TrackerOptions tracker;
  ArSessionOptions session;
  OverlayOptions overlay;
  std::string source_name;      // for the journal's header
  /// More header fields (session.md's "student" and "exercise"); with
  /// session.given set, the header's "given" lists those commands too.
  nlohmann::ordered_json header_extra = nlohmann::ordered_json::object();
  /// The class key: the journal's chain is HMAC-SHA256 under it (signed), so
  /// that only a holder of the key could have written it (docs/journal.md).
  std::optional<std::string> key;
  /// Who records, where, for whom and since when, written into the header
  /// (after header_extra) and so covered by the chain.
  std::optional<journal::RecordingProvenance> provenance;
};

struct RunSummary {
  int64_t frames = 0;
  int64_t commands = 0;
  std::string final_hash;
  double mean_latency_ms = 0, max_latency_ms = 0;
  int64_t tracked_frames = 0;  // frames in which the world board was tracked
  bool timed = true;           // false: nothing was timed (a re-track from a journal)
};

/// Runs frames from `source`. Throws ArError (or a journal or render error)
/// for what cannot be done; a partial journal is closed, never removed.
RunSummary run_tracked(FrameSource& source, const Rig& rig, const CameraModel& camera, const RunOptions& options,
                       Construction& construction);
/// Desktop mode: no camera; `keys` drive pen, PIP and viewpoint (core's
/// DesktopRig), the scene is drawn from the viewpoint with `view`'s
/// intrinsics (when shown or written). Frame i spans [i/fps, (i+1)/fps) of
/// session time; the keys of its span are applied after it is drawn. Ends
/// when the keys quit (after one more frame, showing their effect) or after
/// max_frames. Without `keys`: the window's keys (needs options.show), with
/// a real clock; a key file's keys (key_source.h) make the journal the same
/// bytes on every run.
RunSummary run_desktop(const RunOptions& options, Construction& construction, const CameraModel& view,
                       KeySource* keys = nullptr);

/// Writes a summary ("frames ...", "commands ...", "hash ...") for the CLI.
void print_summary(std::ostream& out, const RunSummary& s);

}  // namespace c3d::ar
