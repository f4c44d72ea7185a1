#pragma once
// The storage interface of the journal. It knows nothing of SQLite; the
// SQLite store (sqlite_journal.h) is one implementation, the JSON Lines file
// (session_jsonl.h) another.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/core/journal/records.h"

namespace c3d::journal {

/// A journal that cannot be read or written: corrupt, truncated, wrong
/// version, hostile. `code` carries the storage's own error code (SQLite's)
/// where there is one, else 0.
class JournalError : public Error {
 public:
  JournalError(const std::string& message, int code = 0) : Error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

/// Where a resumed journal stood when it was opened again.
struct ResumePoint {
  std::size_t records = 0;  // records it held (the resume record not counted)
  int64_t commands = 0;
  double last_t = 0;        // time of its last record (0 if none)
  bool was_closed = false;  // it had been closed (else its writer was killed)
};

class JournalWriter {
 public:
  virtual ~JournalWriter() = default;
  virtual void write_header(const SessionHeader& header) = 0;
  /// Appends one record (in time order). Never deletes or rewrites anything.
  virtual void append(const Record& record) = 0;
  virtual void append_checkpoint(const Checkpoint& checkpoint) = 0;
  /// Makes everything appended so far durable.
  virtual void flush() = 0;
  /// Flushes and finishes the journal; nothing may be appended after it.
  /// Throws what flushing throws (a destructor cannot report it).
  virtual void close() { flush(); }
};

class JournalReader {
 public:
  virtual ~JournalReader() = default;
  virtual SessionHeader header() const = 0;
  virtual std::size_t record_count() const = 0;
  /// Calls fn for every record from index `first` (0-based) on, in order,
  /// until fn returns false.
  virtual void for_each(std::size_t first,
                        const std::function<bool(std::size_t index, const Record&)>& fn) const = 0;
  /// The latest checkpoint with seq <= `seq`.
  virtual std::optional<Checkpoint> checkpoint_at_or_before(int64_t seq) const = 0;
  /// Index of the record holding command `seq`, if any.
  virtual std::optional<std::size_t> index_of_command(int64_t seq) const = 0;
  /// The seqs of all checkpoints, ascending (for copying a journal). A reader
  /// without checkpoints keeps the default.
  virtual std::vector<int64_t> checkpoint_seqs() const { return {}; }
};

}  // namespace c3d::journal
