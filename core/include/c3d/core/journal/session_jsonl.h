#pragma once
// The JSON Lines interchange of a session (shared/spec/session.md): a header
// line {"format": "c3d-session", "version": 1, ...}, then one record a line,
// each with "t": "sample", "command" (with "seq", "hash", "user"), any other
// key (an event, kept verbatim), and c3d's "checkpoint" lines. Files come
// from students: every line is bounded and checked (docs/journal.md "JSON
// Lines"), and a problem is a SessionLineError naming the line.
#include <cstddef>
#include <functional>
#include <istream>
#include <memory>
#include <ostream>
#include <string>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"

namespace c3d::journal {

/// A problem at a line of a session file; what() is "line N: ...".
class SessionLineError : public JournalError {
 public:
  SessionLineError(std::size_t line, const std::string& message)
      : JournalError("line " + std::to_string(line) + ": " + message), line_(line) {}
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

/// A line is at most this long (as scene files), except a checkpoint line,
/// which holds a state of up to kMaxCheckpointBytes in base64.
inline constexpr std::size_t kMaxSessionLineBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxCheckpointLineBytes = std::size_t{96} << 20;

struct SessionJsonlStats {
  std::size_t lines = 0;        // lines read, blank ones included
  std::size_t records = 0;      // samples, commands and events
  std::size_t checkpoints = 0;
  std::size_t skipped_keys = 0; // keys a record line held that c3d does not know
};

struct SessionJsonlHandler {
  std::function<void(const SessionHeader&)> header;
  /// `index` counts records from 0 (checkpoint lines are not records).
  std::function<void(std::size_t line, std::size_t index, const Record&)> record;
  std::function<void(std::size_t line, const Checkpoint&)> checkpoint;
};

/// Reads a whole session file in one pass, in bounded memory. Throws
/// SessionLineError at the first bad line (JournalError for an empty file).
SessionJsonlStats read_session_jsonl(std::istream& in, const SessionJsonlHandler& handler);

/// A session file as a JournalReader. Opening reads and checks the whole file
/// once and keeps a sparse index (memory: a few bytes per command and per
/// thousand records), so that for_each can start anywhere.
class JsonlSessionReader final : public JournalReader {
 public:
  explicit JsonlSessionReader(const std::string& path);
  ~JsonlSessionReader() override;

  SessionHeader header() const override;
  std::size_t record_count() const override;
  void for_each(std::size_t first,
                const std::function<bool(std::size_t, const Record&)>& fn) const override;
  std::optional<Checkpoint> checkpoint_at_or_before(int64_t seq) const override;
  std::optional<std::size_t> index_of_command(int64_t seq) const override;
  std::vector<int64_t> checkpoint_seqs() const override;
  const SessionJsonlStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The lines c3d writes (without the newline): the canonical form, so that
/// export -> import -> export is byte-identical.
std::string session_header_line(const SessionHeader& header);
std::string session_record_line(const Record& record);
/// `t` is the time of the checkpoint's command.
std::string session_checkpoint_line(double t, const Checkpoint& checkpoint);

struct JsonlWriteOptions {
  bool checkpoints = true;  // write the checkpoints, each after its command
};

/// Writes `reader` as a session file.
void write_session_jsonl(const JournalReader& reader, std::ostream& out,
                         const JsonlWriteOptions& options = {});

}  // namespace c3d::journal
