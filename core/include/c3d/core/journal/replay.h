#pragma once
// Replaying a session: the records of a JournalReader delivered in order,
// command records applied to a Construction, samples and other records handed
// to sinks (the interaction layer, the simulator). Time is injected: the
// replayer delivers the records whose time the clock has reached and never
// reads a wall clock. In verify mode the state hash after every command is
// compared with the recorded one and the first divergence is reported, with
// where it happened (rr's "replay diverged").
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"

namespace c3d::journal {

/// Session time now (seconds since the session's start). The replayer
/// delivers every record with t <= clock().
using SessionClock = std::function<double()>;
/// A clock that is always past the end: replay as fast as possible.
SessionClock as_fast_as_possible();

using SampleSink = std::function<void(const Sample&)>;
using EventSink = std::function<void(const EventRecord&)>;
/// Called after a command record has been applied (and verified).
using CommandSink = std::function<void(const CommandRecord&, const CommandOutcome&)>;

struct ReplayOptions {
  /// Compare the state hash after every command that has one recorded (and the
  /// hash of every checkpoint the replay passes) with the replayed state.
  bool verify = false;
  /// Stop after the last record with t <= until_t (session seconds).
  std::optional<double> until_t;
  /// Stop right after the command with this seq.
  std::optional<int64_t> until_seq;
  /// Start from the journal's latest checkpoint at or before the stop (or the
  /// end): the construction is restored from it and only the records after
  /// its command are delivered. A checkpoint that does not restore exactly is
  /// skipped (ReplayResult::checkpoint_error) and replay starts at record 0.
  bool seek = false;
};

/// The first record at which the replay does not reproduce the recording.
struct Divergence {
  enum class Reason {
    HashMismatch,        // the state hash after the command differs from the recorded one
    CommandRejected,     // the kernel rejected a command (recorded sessions hold accepted ones)
    CheckpointMismatch,  // a checkpoint's hash differs from the replayed state at its seq
  };
  Reason reason = Reason::HashMismatch;
  std::size_t record_index = 0;  // 0-based index of the record in the journal
  int64_t seq = 0;
  double t = 0;
  std::string expected;  // recorded hash ("" for a rejected command)
  std::string actual;    // replayed hash ("" for a rejected command)
  std::string message;   // the kernel's message for a rejected command
  nlohmann::ordered_json command;

  /// "replay diverged at record 12 (seq 5, t 1.25): expected hash ..., got
  /// ...; command: {...}".
  std::string describe() const;
};

struct ReplayResult {
  enum class Status {
    Waiting,   // the clock has not reached the next record; call advance() again
    Finished,  // every record was delivered
    Stopped,   // stopped at until_t / until_seq
    Diverged,  // see `divergence`; nothing more is delivered
  };
  Status status = Status::Waiting;
  std::size_t next_index = 0;  // index of the next record to deliver
  std::size_t records = 0;     // records delivered so far (samples, commands, events)
  std::size_t commands = 0, samples = 0, events = 0;
  std::size_t verified = 0;    // command hashes compared (and equal)
  int64_t last_seq = 0;        // seq of the last command applied (or restored), 0 if none
  double last_t = 0;           // time of the last record delivered
  std::optional<Divergence> divergence;
  /// The checkpoint the replay started from (seek), if any.
  std::optional<int64_t> checkpoint_seq;
  /// Why a checkpoint was not used (empty if none was tried or it worked).
  std::string checkpoint_error;

  bool done() const { return status != Status::Waiting; }
};

class Replayer {
 public:
  /// `construction` should be fresh (no objects, no history); the reader and
  /// the construction must outlive the replayer.
  Replayer(const JournalReader& reader, Construction& construction, ReplayOptions options = {},
           SessionClock clock = as_fast_as_possible(), SampleSink samples = {});
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;

  void set_event_sink(EventSink sink) { events_ = std::move(sink); }
  void set_command_sink(CommandSink sink) { commands_ = std::move(sink); }

  /// Delivers, in order, every record whose time the clock has reached, up to
  /// the stop or the first divergence. With the default clock it runs to the
  /// end. Returns the state so far; once done(), further calls do nothing.
  const ReplayResult& advance();
  const ReplayResult& result() const { return result_; }

  /// After a seek, curves, surfaces and solids that only undo or redo can
  /// bring back are rebuilt when the replay reaches that undo or redo. To go on
  /// using the construction with undo/redo after the replayer is gone, call
  /// this first (it rebuilds them all; cost proportional to the history).
  void materialize_history();

 private:
  /// Restores the checkpoint to start from (seek); sets result_.next_index.
  void start();
  /// Delivers one record; false when the replay must stop before or at it.
  bool deliver(std::size_t index, const Record& record);
  bool apply_command(std::size_t index, const CommandRecord& record);
  /// Seq of the last command at or before until_t / until_seq / the end, or
  /// nullopt when there is none.
  std::optional<int64_t> target_seq() const;

  struct Pending;  // lazily rebuilt history of a restored checkpoint
  const JournalReader& reader_;
  Construction& construction_;
  ReplayOptions options_;
  SessionClock clock_;
  SampleSink samples_;
  EventSink events_;
  CommandSink commands_;
  std::unique_ptr<Pending> pending_;
  std::vector<int64_t> checkpoint_seqs_;  // verify: the checkpoints to compare, ascending
  ReplayResult result_;
  bool started_ = false;
};

/// Replays `reader` into `construction` to the end or the stop, ignoring time;
/// the construction is then complete (materialize_history() done).
ReplayResult replay(const JournalReader& reader, Construction& construction,
                    const ReplayOptions& options = {}, SampleSink samples = {});

}  // namespace c3d::journal
