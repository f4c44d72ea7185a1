#include "c3d/core/journal/replay.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/errors.h"
#include "c3d/core/number_text.h"
#include "c3d/core/state_hash.h"

namespace c3d::journal {

namespace {

/// The single record at `index`, or nullopt.
std::optional<Record> record_at(const JournalReader& reader, std::size_t index) {
  std::optional<Record> out;
  if (index >= reader.record_count()) return out;
  reader.for_each(index, [&](std::size_t, const Record& r) {
    out = r;
    return false;
  });
  return out;
}

/// Time of the record of command `seq`, or nullopt if there is none.
std::optional<double> time_of_command(const JournalReader& reader, int64_t seq) {
  const auto index = reader.index_of_command(seq);
  if (!index) return std::nullopt;
  const auto r = record_at(reader, *index);
  if (!r) return std::nullopt;
  return time_of(*r);
}

}  // namespace

SessionClock as_fast_as_possible() {
  return [] { return std::numeric_limits<double>::infinity(); };
}

std::string Divergence::describe() const {
  std::ostringstream s;
  s << "replay diverged at record " << record_index << " (seq " << seq << ", t " << round_trip_text(t)
    << "): ";
  switch (reason) {
    case Reason::HashMismatch: s << "expected hash " << expected << ", got " << actual; break;
    case Reason::CommandRejected: s << "the kernel rejected the command: " << message; break;
    case Reason::CheckpointMismatch:
      s << "the checkpoint does not match the replay";
      if (!expected.empty()) s << " (checkpoint hash " << expected << ", replayed " << actual << ")";
      if (!message.empty()) s << ": " << message;
      break;
  }
  s << "; command: " << command.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  return s.str();
}

/// The history of a construction restored from a checkpoint, rebuilt as the
/// replay's undos and redos reach it.
struct Replayer::Pending {
  ConstructionSnapshot snapshot;
};

Replayer::Replayer(const JournalReader& reader, Construction& construction, ReplayOptions options,
                   SessionClock clock, SampleSink samples)
    : reader_(reader), construction_(construction), options_(std::move(options)),
      clock_(clock ? std::move(clock) : as_fast_as_possible()), samples_(std::move(samples)) {}

Replayer::~Replayer() = default;

void Replayer::materialize_history() {
  if (pending_) pending_->snapshot.materialize_all();
}

std::optional<int64_t> Replayer::target_seq() const {
  std::optional<int64_t> target;
  if (options_.until_t) {
    // The last command at or before until_t: commands are in time order, so
    // grow a bracket [lo valid, hi invalid) and bisect it. Under-estimating
    // (gaps in seq) only starts from an earlier checkpoint.
    const double until = *options_.until_t;
    auto ok = [&](int64_t seq) {
      const auto t = time_of_command(reader_, seq);
      return t && *t <= until;
    };
    if (!ok(1)) return std::nullopt;
    int64_t lo = 1, hi = 2;
    while (hi < (int64_t{1} << 62) && ok(hi)) lo = hi, hi *= 2;
    while (hi - lo > 1) {
      const int64_t mid = lo + (hi - lo) / 2;
      (ok(mid) ? lo : hi) = mid;
    }
    target = lo;
  }
  if (options_.until_seq) target = target ? std::min(*target, *options_.until_seq) : *options_.until_seq;
  return target ? target : std::optional<int64_t>(std::numeric_limits<int64_t>::max());
}

void Replayer::start() {
  started_ = true;
  if (options_.verify) {
    checkpoint_seqs_ = reader_.checkpoint_seqs();
    std::sort(checkpoint_seqs_.begin(), checkpoint_seqs_.end());
  }
  if (!options_.seek) return;
  const auto target = target_seq();
  if (!target) return;
  const auto checkpoint = reader_.checkpoint_at_or_before(*target);
  if (!checkpoint) return;
  const auto index = reader_.index_of_command(checkpoint->seq);
  const auto record = index ? record_at(reader_, *index) : std::nullopt;
  const CommandRecord* command = record ? std::get_if<CommandRecord>(&*record) : nullptr;
  if (!command) {
    result_.checkpoint_error = "the checkpoint after seq " + std::to_string(checkpoint->seq) +
                               " has no command record of that seq";
    return;
  }
  if (command->hash && *command->hash != checkpoint->hash) {
    result_.checkpoint_error = "the checkpoint after seq " + std::to_string(checkpoint->seq) +
                               " has hash " + checkpoint->hash + ", the command recorded " +
                               *command->hash;
    return;
  }
  try {
    pending_ = std::make_unique<Pending>(
        Pending{ConstructionSnapshot::restore(construction_, checkpoint->state, checkpoint->hash)});
  } catch (const SnapshotError& e) {
    result_.checkpoint_error = e.what();
    return;  // restore left the construction empty: replay from the start
  }
  result_.next_index = *index + 1;
  result_.last_seq = checkpoint->seq;
  result_.last_t = command->t;
  result_.checkpoint_seq = checkpoint->seq;
}

const ReplayResult& Replayer::advance() {
  if (result_.done()) return result_;
  if (!started_) start();
  const double now = clock_();
  bool interrupted = false;  // stopped before the end of the journal
  if (result_.next_index < reader_.record_count())
    reader_.for_each(result_.next_index, [&](std::size_t index, const Record& record) {
      const double t = time_of(record);
      if (options_.until_t && t > *options_.until_t) {
        result_.status = ReplayResult::Status::Stopped;
      } else if (t > now) {
        result_.status = ReplayResult::Status::Waiting;
      } else if (deliver(index, record)) {
        return true;
      }
      interrupted = true;
      return false;
    });
  if (!interrupted) result_.status = ReplayResult::Status::Finished;
  return result_;
}

bool Replayer::deliver(std::size_t index, const Record& record) {
  if (const auto* command = std::get_if<CommandRecord>(&record)) return apply_command(index, *command);
  if (const auto* sample = std::get_if<Sample>(&record)) {
    if (samples_) samples_(*sample);
    ++result_.samples;
  } else if (const auto* event = std::get_if<EventRecord>(&record)) {
    if (events_) events_(*event);
    ++result_.events;
  }
  ++result_.records;
  result_.last_t = time_of(record);
  result_.next_index = index + 1;
  return true;
}

bool Replayer::apply_command(std::size_t index, const CommandRecord& record) {
  // A record written by hand may leave seq out: then it is its position.
  const int64_t seq = record.seq > 0 ? record.seq : result_.last_seq + 1;
  if (options_.until_seq && seq > *options_.until_seq) {
    result_.status = ReplayResult::Status::Stopped;
    return false;
  }
  auto diverge = [&](Divergence::Reason reason) -> Divergence& {
    Divergence d;
    d.reason = reason;
    d.record_index = index;
    d.seq = seq;
    d.t = record.t;
    d.command = record.command;
    result_.divergence = std::move(d);
    result_.status = ReplayResult::Status::Diverged;
    return *result_.divergence;
  };

  const nlohmann::json command(record.command);
  CommandOutcome outcome;
  try {
    if (pending_) pending_->snapshot.prepare(command);
  } catch (const SnapshotError& e) {
    diverge(Divergence::Reason::CheckpointMismatch).message = e.what();
    return false;
  }
  try {
    outcome = construction_.apply(command);
  } catch (const std::exception& e) {
    diverge(Divergence::Reason::CommandRejected).message = e.what();
    return false;
  }
  ++result_.commands;
  ++result_.records;
  result_.last_seq = seq;
  result_.last_t = record.t;
  result_.next_index = index + 1;

  if (options_.verify) {
    const std::string actual = state_hash(construction_);
    if (record.hash) {
      if (actual != *record.hash) {
        Divergence& d = diverge(Divergence::Reason::HashMismatch);
        d.expected = *record.hash;
        d.actual = actual;
        result_.next_index = index;  // the diverging record
        return false;
      }
      ++result_.verified;
    }
    if (std::binary_search(checkpoint_seqs_.begin(), checkpoint_seqs_.end(), seq))
      if (const auto cp = reader_.checkpoint_at_or_before(seq); cp && cp->seq == seq && cp->hash != actual) {
        Divergence& d = diverge(Divergence::Reason::CheckpointMismatch);
        d.expected = cp->hash;
        d.actual = actual;
        result_.next_index = index;
        return false;
      }
  }
  if (commands_) commands_(record, outcome);
  if (options_.until_seq && seq >= *options_.until_seq) {
    result_.status = ReplayResult::Status::Stopped;
    return false;
  }
  return true;
}

ReplayResult replay(const JournalReader& reader, Construction& construction,
                    const ReplayOptions& options, SampleSink samples) {
  Replayer replayer(reader, construction, options, as_fast_as_possible(), std::move(samples));
  ReplayResult result = replayer.advance();
  replayer.materialize_history();
  return result;
}

}  // namespace c3d::journal
