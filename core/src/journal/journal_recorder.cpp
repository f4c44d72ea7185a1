#include "c3d/core/journal/journal_recorder.h"

#include <algorithm>

#include "c3d/core/journal/record_validation.h"
#include "journal_json.h"

namespace c3d::journal {

Recorder::Recorder(std::unique_ptr<JournalWriter> writer, const SessionHeader& header,
                   RecorderOptions options)
    : writer_(std::move(writer)), options_(std::move(options)) {
  if (!writer_) throw JournalError("the recorder needs a writer");
  check_options();
  writer_->write_header(header);
  start({});
}

Recorder::Recorder(std::unique_ptr<JournalWriter> writer, const ResumePoint& from,
                   const std::vector<CommandRecord>& prior_commands, RecorderOptions options)
    : writer_(std::move(writer)), options_(std::move(options)) {
  if (!writer_) throw JournalError("the recorder needs a writer");
  if (prior_commands.size() != static_cast<std::size_t>(from.commands))
    throw JournalError("the resumed journal holds " + std::to_string(from.commands) +
                       " commands but " + std::to_string(prior_commands.size()) + " were given");
  check_options();
  next_seq_ = from.commands + 1;
  last_t_ = from.last_t;
  start(prior_commands);
}

void Recorder::check_options() {
  if (options_.queue_capacity < 32) throw JournalError("the recorder's queue must hold 32 records at least");
  if (options_.batch_records < 1) options_.batch_records = 1;
  sample_limit_ = options_.queue_capacity - std::max<std::size_t>(16, options_.queue_capacity / 16);
  batch_records_ = options_.batch_records;
  block_samples_ = options_.samples_when_full == FullPolicy::Block;
}

void Recorder::start(const std::vector<CommandRecord>& prior_commands) {
  queue_.reserve(options_.queue_capacity + 1);
  thread_ = std::thread([this] { run(); });
  if (options_.checkpoint_every > 0) {
    cp_maker_ = std::make_unique<CheckpointMaker>(
        options_.checkpoint_every, options_.registry ? *options_.registry : OperationRegistry::builtin());
    // The shadow follows the journal's earlier commands first; their
    // checkpoints are in the journal already.
    for (const auto& c : prior_commands) cp_maker_->after(c);
    cp_followed_ = cp_queued_ = prior_commands.size();
    cp_thread_ = std::thread([this] { run_checkpoints(); });
  }
}

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
  }
}

void Recorder::throw_if_failed_locked() const {
  if (!error_.empty()) throw JournalError("the journal's writer failed: " + error_);
  if (closed_ || stop_) throw JournalError("the recorder is closed");
}

void Recorder::push_locked(Record&& r) {
  const double t = time_of(r);
  if (dropped_pending_ || invalid_pending_) {
    nlohmann::ordered_json data{{"dropped", dropped_pending_}, {"invalid", invalid_pending_}};
    queue_.push_back(EventRecord{t, kLossEventKey, std::move(data)});
    dropped_pending_ = invalid_pending_ = 0;
    ++stats_.accepted;
    ++queued_;
  }
  queue_.push_back(std::move(r));
  last_t_ = t;
  ++stats_.accepted;
  ++queued_;
  stats_.max_queue_depth = std::max(stats_.max_queue_depth, queue_.size());
}

void Recorder::wait_for_room(std::unique_lock<std::mutex>& lock) {
  // One slot for a pending loss record, one for the record.
  if (queue_.size() + 2 > options_.queue_capacity) {
    flush_requested_ = true;
    work_.notify_one();
  }
  room_.wait(lock, [&] {
    return !error_.empty() || stop_ || queue_.size() + 2 <= options_.queue_capacity;
  });
  throw_if_failed_locked();
}

bool Recorder::record_sample(Sample sample) {
  bool valid = true;
  try {
    validate_sample(sample);
  } catch (const JournalError&) {
    valid = false;
  }
  bool notify = false;
  {
    std::unique_lock lock(mu_);
    if (!error_.empty() || closed_ || stop_) {
      ++stats_.dropped_samples;
      return false;
    }
    if (!valid) {
      ++stats_.invalid_samples;
      ++invalid_pending_;
      return false;
    }
    if (queue_.size() + 2 > sample_limit_) {
      if (!block_samples_) {
        ++stats_.dropped_samples;
        ++dropped_pending_;
        return false;
      }
      flush_requested_ = true;
      work_.notify_one();
      room_.wait(lock, [&] {
        return !error_.empty() || stop_ || queue_.size() + 2 <= sample_limit_;
      });
      if (!error_.empty() || stop_) {
        ++stats_.dropped_samples;
        return false;
      }
    }
    if (dropped_pending_ || invalid_pending_) {
      push_locked(std::move(sample));
    } else {  // the common case, without a temporary Record
      last_t_ = sample.t;
      queue_.emplace_back(std::in_place_type<Sample>, std::move(sample));
      ++stats_.accepted;
      ++queued_;
      stats_.max_queue_depth = std::max(stats_.max_queue_depth, queue_.size());
    }
    notify = queue_.size() >= batch_records_ && queue_.size() < batch_records_ + 2;
  }
  if (notify) work_.notify_one();
  return true;
}

void Recorder::record_command(CommandRecord command) {
  validate_command(command);
  json_text::dump(command.command);  // refuse what the writer could not serialize
  {
    std::unique_lock lock(mu_);
    throw_if_failed_locked();
    if (command.seq == 0) command.seq = next_seq_;
    if (command.seq != next_seq_)
      throw JournalError("the command has seq " + std::to_string(command.seq) + " but is command " +
                         std::to_string(next_seq_) + " (seq counts the commands from 1)");
    wait_for_room(lock);
    ++next_seq_;
    if (cp_maker_) {
      std::lock_guard cp_lock(cp_mu_);  // under mu_ too: the shadow sees the commands in seq order
      cp_commands_.push_back(command);
      ++cp_queued_;
      cp_work_.notify_one();
    }
    push_locked(std::move(command));
  }
}

void Recorder::record_event(EventRecord event) {
  validate_event(event);
  json_text::dump(event.data);
  std::unique_lock lock(mu_);
  throw_if_failed_locked();
  wait_for_room(lock);
  push_locked(std::move(event));
}

void Recorder::record_checkpoint(Checkpoint checkpoint) {
  validate_checkpoint(checkpoint);
  std::unique_lock lock(mu_);
  throw_if_failed_locked();
  if (checkpoint.seq >= next_seq_)
    throw JournalError("checkpoint " + std::to_string(checkpoint.seq) +
                       ": its command has not been recorded");
  if (options_.checkpoint_every > 0 &&
      checkpoint.seq % static_cast<int64_t>(options_.checkpoint_every) == 0)
    throw JournalError("checkpoint " + std::to_string(checkpoint.seq) +
                       ": the recorder makes the checkpoints of every " +
                       std::to_string(options_.checkpoint_every) + "th command itself");
  wait_for_room(lock);
  checkpoints_.push_back(std::move(checkpoint));
  ++queued_;
}

void Recorder::record(const Record& record) {
  if (const auto* s = std::get_if<Sample>(&record)) record_sample(*s);
  else if (const auto* c = std::get_if<CommandRecord>(&record)) record_command(*c);
  else record_event(std::get<EventRecord>(record));
}

void Recorder::queue_checkpoint(Checkpoint checkpoint) {
  std::unique_lock lock(mu_);
  throw_if_failed_locked();
  wait_for_room(lock);
  checkpoints_.push_back(std::move(checkpoint));
  ++queued_;
}

void Recorder::run_checkpoints() {
  bool following = true;  // false once a checkpoint could not be queued
  std::unique_lock lock(cp_mu_);
  while (true) {
    cp_work_.wait(lock, [&] { return cp_stop_ || !cp_commands_.empty(); });
    if (cp_commands_.empty()) break;  // stopped, and every command followed
    CommandRecord command = std::move(cp_commands_.front());
    cp_commands_.pop_front();
    lock.unlock();
    std::optional<Checkpoint> cp;
    std::string error;
    if (following && (cp = cp_maker_->after(command))) {
      try {
        validate_checkpoint(*cp);
        queue_checkpoint(std::move(*cp));
      } catch (const JournalError& e) {
        error = std::string("checkpoint ") + std::to_string(command.seq) + ": " + e.what();
        cp.reset();
      }
    }
    lock.lock();
    if (cp) ++cp_made_;
    if (cp_error_.empty()) cp_error_ = error.empty() ? cp_maker_->error() : error;
    if (!error.empty()) following = false;
    ++cp_followed_;
    cp_done_.notify_all();
  }
}

void Recorder::flush() {
  if (cp_maker_) {  // the checkpoints of the commands queued so far first
    std::unique_lock cp_lock(cp_mu_);
    const uint64_t target = cp_queued_;
    cp_done_.wait(cp_lock, [&] { return cp_followed_ >= target; });
  }
  std::unique_lock lock(mu_);
  if (!error_.empty()) throw JournalError("the journal's writer failed: " + error_);
  if (closed_) return;
  const uint64_t target = queued_;
  flush_requested_ = true;
  work_.notify_one();
  done_.wait(lock, [&] { return written_ >= target || !error_.empty(); });
  if (!error_.empty()) throw JournalError("the journal's writer failed: " + error_);
}

void Recorder::close() {
  if (cp_thread_.joinable()) {  // follow every recorded command first
    {
      std::lock_guard cp_lock(cp_mu_);
      cp_stop_ = true;
    }
    cp_work_.notify_one();
    cp_thread_.join();
  }
  {
    std::unique_lock lock(mu_);
    if (closed_) {
      if (!error_.empty()) throw JournalError("the journal's writer failed: " + error_);
      return;
    }
    closed_ = true;
    if ((dropped_pending_ || invalid_pending_) && error_.empty()) {
      // The loss is journaled at the time of the last record.
      nlohmann::ordered_json data{{"dropped", dropped_pending_}, {"invalid", invalid_pending_}};
      queue_.push_back(EventRecord{last_t_, kLossEventKey, std::move(data)});
      dropped_pending_ = invalid_pending_ = 0;
      ++stats_.accepted;
      ++queued_;
    }
    stop_ = true;
  }
  work_.notify_one();
  room_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::string error;
  {
    std::lock_guard lock(mu_);
    error = error_;
  }
  if (error.empty()) {
    try {
      writer_->close();
    } catch (const JournalError& e) {
      std::lock_guard lock(mu_);
      error_ = e.what();
      error = error_;
    }
  }
  writer_.reset();
  if (!error.empty()) throw JournalError("the journal's writer failed: " + error);
}

RecorderStats Recorder::stats() const {
  std::lock_guard lock(mu_);
  RecorderStats s = stats_;
  s.committed = committed_;
  s.batches = batches_;
  if (options_.checkpoint_every > 0) {
    std::lock_guard cp_lock(cp_mu_);
    s.checkpoints = cp_made_;
    s.checkpoint_error = cp_error_;
  }
  return s;
}

void Recorder::run() {
  using clock = std::chrono::steady_clock;
  std::vector<Record> batch;
  batch.reserve(options_.queue_capacity + 1);
  std::vector<Checkpoint> cps;
  auto deadline = clock::now() + options_.batch_interval;
  std::unique_lock lock(mu_);
  while (true) {
    work_.wait_until(lock, deadline, [&] {
      const bool pending = !queue_.empty() || !checkpoints_.empty();
      return stop_ || (pending && (flush_requested_ || queue_.size() >= options_.batch_records));
    });
    const bool pending = !queue_.empty() || !checkpoints_.empty();
    if (!pending) {
      flush_requested_ = false;
      if (stop_) break;
      deadline = clock::now() + options_.batch_interval;
      continue;
    }
    if (!stop_ && !flush_requested_ && queue_.size() < options_.batch_records &&
        clock::now() < deadline)
      continue;  // spurious wake-up
    batch.swap(queue_);
    cps.swap(checkpoints_);
    flush_requested_ = false;
    const uint64_t n = batch.size() + cps.size();
    lock.unlock();
    room_.notify_all();
    std::string error;
    try {
      for (const Record& r : batch) writer_->append(r);
      for (const Checkpoint& c : cps) writer_->append_checkpoint(c);
      writer_->flush();
    } catch (const std::exception& e) {
      error = e.what();
    }
    const std::size_t records = batch.size();
    batch.clear();
    cps.clear();
    lock.lock();
    if (!error.empty()) {
      error_ = error;
      queue_.clear();
      checkpoints_.clear();
      done_.notify_all();
      room_.notify_all();
      break;
    }
    written_ += n;
    committed_ += records;
    ++batches_;
    const std::size_t committed = committed_;
    done_.notify_all();
    if (options_.on_commit) {
      lock.unlock();
      options_.on_commit(committed);
      lock.lock();
    }
    deadline = clock::now() + options_.batch_interval;
  }
}

}  // namespace c3d::journal
