#pragma once
// Recording without stalling the frame (docs/journal.md "Recording"): the
// caller's thread puts records into a bounded in-memory queue; a writer
// thread drains it into a JournalWriter in batched transactions, every
// `batch_interval` or every `batch_records` records, whichever comes first.
//
// When the queue is full: a sample is dropped (or, with FullPolicy::Block,
// waited for) and counted; a command, event or checkpoint always waits for
// room, so none is ever lost. Samples that fail validate_sample are refused
// and counted. Every loss is journaled: before the next accepted record the
// recorder appends a "journal_loss" record {"dropped": n, "invalid": m} at
// that record's time. The recorder never reads a clock for anything it
// stores; the clock only decides when a batch is committed.
//
// Checkpoints: with `checkpoint_every` N (default 64), a third thread follows
// the recorded commands in a shadow construction (CheckpointMaker) and queues
// a checkpoint after every N-th command, so that capturing (cost proportional
// to the history) never runs on the caller's thread.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "c3d/core/journal/checkpoint_maker.h"
#include "c3d/core/journal/journal_store.h"

namespace c3d::journal {

/// The key of the record that says how many samples were lost.
inline constexpr const char* kLossEventKey = "journal_loss";

enum class FullPolicy {
  DropSamples,  // the live runtime: the frame thread never waits for a sample
  Block,        // copies and benchmarks: wait for room, lose nothing
};

struct RecorderOptions {
  /// Records the queue holds at most. Samples may use all but a reserve of
  /// max(16, capacity / 16) that keeps room for commands and loss records.
  std::size_t queue_capacity = 16384;
  std::chrono::milliseconds batch_interval{20};
  std::size_t batch_records = 1000;
  FullPolicy samples_when_full = FullPolicy::DropSamples;
  /// A checkpoint after every command whose seq is a multiple of this (0:
  /// none but those given to record_checkpoint).
  std::size_t checkpoint_every = kDefaultCheckpointInterval;
  /// The operations the recorded commands use (nullptr: the builtin ones).
  const OperationRegistry* registry = nullptr;
  /// Called on the writer thread after each commit with the number of
  /// records committed so far (monitoring, tests).
  std::function<void(std::size_t committed)> on_commit;
};

struct RecorderStats {
  uint64_t accepted = 0;         // records queued (loss records included)
  uint64_t dropped_samples = 0;  // refused: the queue was full
  uint64_t invalid_samples = 0;  // refused by validate_sample
  uint64_t committed = 0;        // records committed to the journal
  uint64_t batches = 0;          // transactions committed
  std::size_t max_queue_depth = 0;
  uint64_t checkpoints = 0;      // checkpoints made by the recorder itself
  /// Why the recorder stopped making checkpoints ("" if it did not): the
  /// shadow construction rejected a command or reached another state hash
  /// than the one recorded.
  std::string checkpoint_error;
};

class Recorder {
 public:
  /// Writes `header` (on this thread), then starts the writer thread.
  Recorder(std::unique_ptr<JournalWriter> writer, const SessionHeader& header,
           RecorderOptions options = {});
  /// Continues a journal opened by SqliteJournalWriter::resume (no header is
  /// written): commands are numbered on from `from`, and the checkpoint
  /// thread first follows `prior_commands`, the journal's commands so far.
  Recorder(std::unique_ptr<JournalWriter> writer, const ResumePoint& from,
           const std::vector<CommandRecord>& prior_commands, RecorderOptions options = {});
  /// close(), with errors swallowed.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Queues a sample; false when it was dropped (queue full, writer failed)
  /// or refused (invalid). Never blocks under FullPolicy::DropSamples.
  bool record_sample(Sample sample);
  /// Queue a command (seq 0: the next one), event or checkpoint, waiting for
  /// room if the queue is full. Throw JournalError for an invalid record
  /// (nothing is queued) or when the writer has failed. With checkpoint_every
  /// N, a checkpoint given here for a seq that is a multiple of N is refused
  /// (the recorder makes that one itself).
  void record_command(CommandRecord command);
  void record_event(EventRecord event);
  void record_checkpoint(Checkpoint checkpoint);
  /// Dispatches by kind (a refused sample is counted, as in record_sample).
  void record(const Record& record);

  /// Waits until everything queued so far is committed.
  void flush();
  /// Journals any pending loss, drains the queue, commits and closes the
  /// writer. Throws the writer's error, if it failed. Idempotent.
  void close();

  RecorderStats stats() const;

 private:
  void check_options();
  void start(const std::vector<CommandRecord>& prior_commands);
  void run();
  /// The checkpoint thread: follows the commands, queues checkpoints.
  void run_checkpoints();
  void queue_checkpoint(Checkpoint checkpoint);
  /// Under the lock: pushes a pending loss record (at time t), then `r`.
  void push_locked(Record&& r);
  void wait_for_room(std::unique_lock<std::mutex>& lock);
  void throw_if_failed_locked() const;

  std::unique_ptr<JournalWriter> writer_;
  RecorderOptions options_;

  // What every record_*() call touches, together (the writer takes the
  // lock once a batch, so these lines move between cores once a batch).
  alignas(64) mutable std::mutex mu_;
  std::vector<Record> queue_;
  std::size_t sample_limit_ = 0, batch_records_ = 0;  // from options_
  bool block_samples_ = false;
  uint64_t dropped_pending_ = 0, invalid_pending_ = 0;
  int64_t next_seq_ = 1;
  double last_t_ = 0;
  uint64_t queued_ = 0;  // records and checkpoints queued, for flush()
  bool flush_requested_ = false, stop_ = false, closed_ = false;
  RecorderStats stats_;  // the producers' counters
  std::vector<Checkpoint> checkpoints_;
  std::string error_;
  // The writer's side, on lines of its own: waking and committing do not
  // touch what producers touch.
  alignas(64) std::condition_variable work_;  // the writer waits for a batch
  alignas(64) std::condition_variable room_;  // producers wait for room
  std::condition_variable done_;              // flush() waits for commits
  uint64_t written_ = 0;                      // records and checkpoints written
  uint64_t committed_ = 0, batches_ = 0;
  std::thread thread_;
  // The checkpoint thread's side (its own lock: the frame never waits for it).
  mutable std::mutex cp_mu_;
  std::condition_variable cp_work_, cp_done_;
  std::deque<CommandRecord> cp_commands_;
  uint64_t cp_queued_ = 0, cp_followed_ = 0;  // commands given to / followed by the shadow
  bool cp_stop_ = false;
  uint64_t cp_made_ = 0;
  std::string cp_error_;
  std::unique_ptr<CheckpointMaker> cp_maker_;
  std::thread cp_thread_;
};

}  // namespace c3d::journal
