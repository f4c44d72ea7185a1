#pragma once
// Internal: the person's body and devices, and the primitive actions of the
// pen (reach, dwell, click, press a PIP widget, drag) turned into samples at
// the session's rate. The Performer owns the session clock: every tick it
// samples every device of every user (noise and latency applied), feeds the
// samples to the live InteractionLayer and writes samples, commands and UI
// events to the journal. In desktop mode the same primitives become key
// events (InteractionLayer::feed_key) on the virtual devices' 1 cm grid.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/sim/synth/synthesize.h"
#include "c3d/core/seeded_random.h"

namespace c3d::sim::synth::detail {

using interaction::Pose;

/// Where a user stands and what they hold (the intended, noise-free poses).
struct Body {
  int64_t user = 0;
  Vec3 head = Vec3::Zero();  // eyes
  Vec3 hand = Vec3::Zero();  // the pen hand's grip, for the pen's orientation
  Pose pip;                  // the panel, held still
  Vec3 tip = Vec3::Zero();   // the pen's tip now
  bool button = false;
  Vec3 gaze = Vec3::Zero();  // smoothed point the head looks at
  std::deque<std::array<Pose, 3>> history;  // recent intended poses (latency)
};

class Performer {
 public:
  Performer(interaction::InteractionLayer& layer, const SynthOptions& options,
            journal::JournalWriter& out, std::vector<Body> bodies);

  /// One step of the clock: a sample of every device (tracked mode).
  void tick();
  /// Stays still for `seconds` (at least one tick).
  void dwell(int64_t user, double seconds);
  /// Moves the pen's tip to `target` on a minimum-jerk path, button as it is.
  void reach(int64_t user, const Vec3& target, double duration_scale = 1.0);
  /// The pen's primary button goes down or up (at least one step).
  void set_button(int64_t user, bool down);
  /// Reach, rest, press, release at `tip`.
  void click(int64_t user, const Vec3& tip);
  /// Presses the named widget of the user's PIP (it must be on the panel now).
  void press_widget(int64_t user, const std::string& name);
  /// Presses a slider widget at fraction `fraction` of its track.
  void press_slider(int64_t user, const std::string& name, double fraction);
  /// Press at `from`, move through `path` (the last is the end), release.
  void drag(int64_t user, const Vec3& from, const std::vector<Vec3>& path);

  /// A widget's rectangle now, if it is on the user's panel.
  std::optional<interaction::Widget> widget(int64_t user, const std::string& name) const;
  /// World point of a panel point of the user's PIP (intended pose).
  Vec3 panel_point(int64_t user, double x, double y, double z) const;
  /// Whether a world point is in the slab over the user's (or any user's) panel.
  bool at_any_pip(const Vec3& p) const;
  /// Where the pen's tip is (what the layer last saw in desktop mode).
  Vec3 tip(int64_t user) const;
  /// Desktop mode: the grid point nearest `p` the virtual pen can reach.
  Vec3 reachable(int64_t user, const Vec3& p) const;
  bool desktop() const { return opt_.desktop; }

  double time() const;
  SynthResult& result() { return result_; }
  interaction::InteractionLayer& layer() { return layer_; }
  SeededRandom& motion() { return motion_; }

  /// Ends the session: a last rest and the final flush.
  void finish();

 private:
  Body& body(int64_t user);
  const Body& body(int64_t user) const;
  std::array<Pose, 3> intended(Body& b);  // hmd, pip, pen now (and the head's smoothing)
  journal::Sample observe(const Pose& pose, interaction::DeviceType d, int64_t user,
                          int64_t buttons);
  void record(interaction::LayerOutput&& out);
  void maybe_flush();
  // Desktop mode.
  void key(int64_t user, const std::string& k, bool down = true);
  void desktop_reach(int64_t user, const Vec3& target);
  void desktop_start(int64_t user);

  interaction::InteractionLayer& layer_;
  SynthOptions opt_;
  journal::JournalWriter& out_;
  std::vector<Body> bodies_;
  int64_t tick_ = 0;
  int64_t latency_ticks_ = 0;
  SeededRandom motion_, jitter_, drops_;
  SynthResult result_;
  int64_t unflushed_ = 0;
  std::map<int64_t, bool> desktop_started_;
};

}  // namespace c3d::sim::synth::detail
