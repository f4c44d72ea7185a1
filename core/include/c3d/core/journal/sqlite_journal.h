#pragma once
// The SQLite store of the journal (docs/journal.md): one file per session,
// WAL with synchronous=NORMAL while it is written, a single self-contained
// file once closed. Appends only; nothing is ever updated or deleted. Every
// record carries its link of the digest chain (record_digest.h). The reader
// treats the file as untrusted: any malformed content is a JournalError.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/record_digest.h"

namespace c3d::journal {

struct SqliteJournalOptions {
  /// A teacher's key: the chain is HMAC-SHA256 under it instead of SHA-256.
  std::optional<std::string> key;
  /// Samples go to the file as one chunk per flush(), or sooner once a chunk
  /// holds this many (at most 65,536).
  std::size_t max_chunk_samples = 4096;
};

/// The record a resumed journal starts with ({"records": n, "closed": bool}:
/// how many records it held and whether it had been closed).
inline constexpr const char* kResumedEventKey = "journal_resumed";

class SqliteJournalWriter final : public JournalWriter {
 public:
  /// Creates a new journal at `path`. Refuses a path that exists (a journal
  /// is never overwritten). Throws JournalError.
  explicit SqliteJournalWriter(const std::string& path, SqliteJournalOptions options = {});
  /// Opens an existing journal to append to it, as a server restarted after a
  /// crash or a clean stop does: the WAL of a killed writer is recovered, an
  /// older schema migrated, the whole chain verified (under options.key: a
  /// journal of another key, or one that was changed, is refused) and
  /// continued, and a kResumedEventKey record (at the last record's time) is
  /// appended and committed. The header is already written. Throws JournalError.
  static std::unique_ptr<SqliteJournalWriter> resume(const std::string& path,
                                                     SqliteJournalOptions options = {});
  /// close(), with errors swallowed.
  ~SqliteJournalWriter() override;
  SqliteJournalWriter(const SqliteJournalWriter&) = delete;
  SqliteJournalWriter& operator=(const SqliteJournalWriter&) = delete;

  /// Exactly once, before any record; committed at once.
  void write_header(const SessionHeader& header) override;
  /// Validates (record_validation.h) and appends. A command's seq must be
  /// its position among the commands (1, 2, ...); seq 0 means "its position".
  void append(const Record& record) override;
  /// The checkpoint of an already appended command; one per seq.
  void append_checkpoint(const Checkpoint& checkpoint) override;
  /// Commits everything appended so far as one transaction (one chunk of
  /// samples; a link of the stored chain once 256 records have come since
  /// the last link).
  void flush() override;
  /// Flushes, marks the journal closed, merges the WAL and leaves the file in
  /// rollback-journal mode (one self-contained file). Idempotent.
  void close() override;

  std::size_t record_count() const;
  int64_t command_count() const;
  /// Where the journal stood when resume() opened it (all zero for a new one).
  const ResumePoint& resumed_from() const { return resume_; }

 private:
  struct ResumeTag {};
  SqliteJournalWriter(ResumeTag, const std::string& path, SqliteJournalOptions options);
  ResumePoint resume_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A consistent copy of a journal that may be being written (a live room's):
/// one read transaction's state, WAL included, as a self-contained file at
/// `copy_path` (which must not exist). Throws JournalError.
void snapshot_journal(const std::string& path, const std::string& copy_path);

/// A link of the chain as stored at some commits: the digest after `records`
/// records; `closed` on the link written by close().
struct ChainMark {
  std::size_t records = 0;
  Digest digest{};
  bool closed = false;
};

/// The digest a store kept with a record: all 32 bytes (commands, events) or
/// the first kSampleTagBytes (samples).
struct StoredDigest {
  Digest bytes{};
  std::size_t length = 0;
  bool matches(const Digest& d) const;
};

class SqliteJournalReader final : public JournalReader {
 public:
  /// Opens an existing journal read-only (it is never modified; a journal of
  /// an older schema is upgraded in memory). Throws JournalError for anything
  /// that is not a readable c3d journal, with a sentence saying why.
  explicit SqliteJournalReader(const std::string& path);
  ~SqliteJournalReader() override;
  SqliteJournalReader(const SqliteJournalReader&) = delete;
  SqliteJournalReader& operator=(const SqliteJournalReader&) = delete;

  SessionHeader header() const override;
  std::size_t record_count() const override;
  /// Reads one consistent snapshot (a read transaction). Throws JournalError
  /// at the first record that is malformed, missing or stored twice.
  void for_each(std::size_t first,
                const std::function<bool(std::size_t, const Record&)>& fn) const override;
  std::optional<Checkpoint> checkpoint_at_or_before(int64_t seq) const override;
  std::optional<std::size_t> index_of_command(int64_t seq) const override;
  std::vector<int64_t> checkpoint_seqs() const override;

  // For the verifier (journal_verify.h) and `c3d journal info`.
  /// "sha-256" or "hmac-sha-256".
  std::string digest_algorithm() const;
  Digest header_digest() const;
  using StoredRecordFn =
      std::function<bool(std::size_t index, const Record&, const StoredDigest&)>;
  void for_each_stored(std::size_t first, const StoredRecordFn& fn) const;
  std::vector<ChainMark> chain_marks() const;
  void for_each_checkpoint(const std::function<void(const Checkpoint&, const Digest&)>& fn) const;
  std::vector<std::string> device_names() const;
  /// PRAGMA integrity_check: "ok", or SQLite's first complaints.
  std::string integrity_check() const;
  /// Size of the file in bytes (with its WAL, if one is pending).
  std::size_t file_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3d::journal
