#pragma once
// Playing a session for display: the journal's command records go through
// core's Replayer (journal/replay.h) into the construction that is drawn, with
// the session time injected (advance_to), optionally verifying every recorded
// state hash; what the users saw besides the construction (highlight,
// selection, preview, the PIP's menus, help note and status line, the poses of
// pens, PIPs and HMDs) comes from one of two sources:
//   * UiSource::Layer: the samples are fed to an InteractionLayer on a shadow
//     construction of its own, so the layer derives exactly the state it had
//     when the session was recorded (its commands go to the shadow only; the
//     drawn construction follows the journal's command records);
//   * UiSource::Events: the recorded UI events (docs/interaction.md "UI
//     events") and the samples' poses, for sessions whose samples do not drive
//     the construction (typed or scripted commands beside free samples).
// Auto picks Layer when the session holds samples and each of its command
// records was issued by a user's pen ("user" set and a hash recorded), else
// Events. A session of samples only has no command records to follow: the
// construction drawn is then the one the layer builds from the samples. Nothing reads a clock: the same session and times give the same
// states.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/replay.h"
#include "c3d/sim/render/construction_scene.h"

namespace c3d::sim::render {

enum class UiSource : uint8_t { Auto, Layer, Events };

struct PlayerOptions {
  UiSource ui = UiSource::Auto;
  bool verify = false;  // compare every recorded state hash (journal::ReplayOptions::verify)
  interaction::InteractionOptions interaction;  // as recorded (docs/interaction.md "Options")
};

/// What the journal holds, from one pass over its records.
struct SessionOverview {
  double start = 0, end = 0;  // times of the first and last record
  std::size_t samples = 0, commands = 0, events = 0;
  std::vector<int64_t> users;  // users with devices or commands, ascending
  bool commands_from_pens = false;  // every command has a user and a hash (a recording)
};
SessionOverview overview_of(const journal::JournalReader& reader);

class SessionPlayer {
 public:
  /// The reader must outlive the player. Throws c3d::Error if the session
  /// cannot be read.
  SessionPlayer(const journal::JournalReader& reader, PlayerOptions options = {});
  ~SessionPlayer();
  SessionPlayer(const SessionPlayer&) = delete;
  SessionPlayer& operator=(const SessionPlayer&) = delete;

  /// Delivers every record with t <= time. Times must not decrease (an
  /// earlier time than before is a c3d::Error). Returns the replay's state;
  /// a divergence (verify) stops delivery and stays in the result.
  const journal::ReplayResult& advance_to(double time);

  const Construction& construction() const;
  const SessionOverview& overview() const { return overview_; }
  UiSource ui_source() const { return ui_; }
  double time() const { return time_; }

  /// Every user's view now (poses, highlight, selection, PIP state), ascending.
  std::vector<interaction::UserView> user_views() const;
  /// The display state for a view from `viewer`'s HMD (nullopt: an observer):
  /// the users, their highlights, selections and previews, the viewer's
  /// hidden layers.
  DisplayState display_state(std::optional<int64_t> viewer, const DisplayOptions& options) const;
  /// The HMD pose of a user, if a sample of it has arrived.
  std::optional<interaction::Pose> hmd_pose(int64_t user) const;
  /// Problems that did not stop the replay (a sample the layer refused), in order.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SessionOverview overview_;
  UiSource ui_ = UiSource::Events;
  double time_ = -1e300;
  std::vector<std::string> warnings_;
};

}  // namespace c3d::sim::render
