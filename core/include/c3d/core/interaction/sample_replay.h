#pragma once
// Replaying a session's tracker samples through the interaction layer, so
// that the commands come from the samples as they did when it was recorded.
// A session of samples only (session.md: "the interaction layer derives the
// commands") is replayed so; a full recording (samples and the commands they
// gave) can be checked so: the derived commands, in order, must equal the
// recorded ones - command, seq and state hash - and the first record that
// differs is named. Time comes from the samples; the same session gives the
// same commands on every run.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"

namespace c3d::interaction {

/// The options a session was recorded with: the header's "interaction" object
/// (docs/interaction.md "Options"), the defaults for what it leaves out.
/// Throws c3d::Error naming a field that has the wrong type or range.
InteractionOptions recorded_interaction_options(const journal::SessionHeader& header);

/// Whether the session's samples drove its commands: feeding its samples to a
/// layer gives the session's first command record before that record is
/// reached. False for a session without samples or without commands, and for
/// typed or scripted commands beside free samples.
bool samples_drive_commands(const journal::JournalReader& reader, const InteractionOptions& options);

/// A command the layer derived from a sample, with what it did.
struct DerivedCommand {
  journal::CommandRecord record;  // t of the sample, seq counted by the layer, user, hash
  CommandOutcome outcome;
};

struct SampleReplayOptions {
  InteractionOptions interaction;
  /// Compare the derived commands with the session's command records (in
  /// order: command text, seq, and the hash where both have one).
  bool compare = false;
  /// Stop after the last sample with t <= until_t (session seconds).
  std::optional<double> until_t;
  /// Stop right after the derived command with this seq.
  std::optional<int64_t> until_seq;
};

/// The first record at which the samples do not give what was recorded.
struct SampleDivergence {
  std::size_t record_index = 0;  // the recorded command (or, for an extra derived one, the sample)
  int64_t seq = 0;
  double t = 0;
  std::string difference;               // "command", "seq", "hash", "missing" or "extra"
  nlohmann::ordered_json recorded;      // the recorded command (null for "extra")
  nlohmann::ordered_json derived;       // the derived command (null for "missing")
  std::string recorded_hash, derived_hash;

  /// "the samples do not reproduce record 12 (seq 5, t 1.25): ...".
  std::string describe() const;
};

struct SampleReplayResult {
  std::size_t samples = 0;   // samples fed to the layer
  std::size_t derived = 0;   // commands the layer issued
  std::size_t recorded = 0;  // command records of the session read (compare)
  std::size_t compared = 0;  // recorded commands equal to their derived ones
  std::size_t events = 0;    // UI events the layer emitted
  int64_t last_seq = 0;      // seq of the last derived command, 0 if none
  double last_t = 0;         // time of the last sample fed
  bool stopped = false;      // stopped at until_t / until_seq
  std::optional<SampleDivergence> divergence;
  /// Samples the layer refused (an earlier time), in order; replay goes on.
  std::vector<std::string> warnings;
};

/// What the replay hands on, each in session order.
struct SampleReplaySinks {
  std::function<void(const journal::Sample&)> sample;  // before the sample is fed
  std::function<void(const DerivedCommand&)> command;
  std::function<void(const journal::EventRecord&)> event;  // the layer's UI events
};

/// Feeds every sample of `reader` to an InteractionLayer over `construction`
/// (fresh: no objects, no history); the session's command records are not
/// applied (with `compare`, they are compared). Stops at the first divergence.
/// Throws what the reader or a sink throws.
SampleReplayResult replay_samples(const journal::JournalReader& reader, Construction& construction,
                                  const SampleReplayOptions& options = {},
                                  const SampleReplaySinks& sinks = {});

}  // namespace c3d::interaction
