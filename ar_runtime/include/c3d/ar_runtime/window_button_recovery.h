#pragma once
// The window's pen button (space bar / left mouse, ButtonInput) of an old AR
// session, recovered from its journal for re-tracking. The journal has no
// record of its own for it: the button only shows in the button bit of pen0's
// tracked samples, OR-ed with the rig's button marker (ArSession::finish).
// So, per ar_frame record:
//   - pen0 tracked in that frame (a pen0 sample and no "lost" ar_tracking
//     record for pen0, whose sample would be the synthetic release) and the
//     old rig's button marker not pressing (by the same rule as the tracker:
//     the marker's id among the frame's detections, inverted for "hidden"):
//     the window button was exactly pen0's bit 0;
//   - otherwise (pen0 not tracked, its sample dropped by the recorder, or the
//     marker pressing and so hiding the window's state): unknown, and the last
//     known state holds (released before the first known one). Nothing in
//     the old session depended on it in those frames, since no pen0 sample
//     carried it.
// With the old rig, re-tracking thus feeds every pen0 sample the bit it had.
#include <cstdint>
#include <optional>
#include <vector>

#include "c3d/ar_runtime/rig.h"
#include "c3d/core/journal/records.h"

namespace c3d::ar {

class WindowButtonRecovery {
 public:
  /// `old_rig`: the rig the old session was tracked with (its header's).
  explicit WindowButtonRecovery(const Rig& old_rig);
  /// Every record of the old journal, in order. Throws ArError for a
  /// malformed ar_frame record.
  void add(const journal::Record& r);
  /// The window button per ar_frame record, in order (call once, at the end).
  std::vector<bool> finish();

 private:
  void close_frame();

  std::optional<int> marker_;
  bool marker_when_hidden_ = false;
  bool in_frame_ = false;
  bool marker_pressing_ = false, pen_lost_ = false, has_sample_ = false;
  int64_t pen_bits_ = 0;
  bool held_ = false;
  std::vector<bool> states_;
};

}  // namespace c3d::ar
