#pragma once
// Checking a journal's digest chain (record_digest.h): the first record that
// was changed, removed or inserted, a changed header or checkpoint, records
// cut from the end of a closed journal.
#include <cstddef>
#include <optional>
#include <string>

#include "c3d/core/journal/sqlite_journal.h"

namespace c3d::journal {

struct VerifyOptions {
  /// The teacher's key of a keyed (HMAC) journal.
  std::optional<std::string> key;
};

struct VerifyReport {
  bool intact = false;       // every digest matches: nothing was changed, removed or inserted
  bool closed = false;       // the recording was closed (else it crashed, or its end was cut)
  bool keyed = false;        // the chain is HMAC-SHA256 under a key
  bool key_missing = false;  // keyed, and no key was given: nothing could be checked
  std::size_t records = 0;   // records the journal holds
  std::size_t verified = 0;  // records whose digest matched, from the first
  std::optional<std::size_t> first_bad_record;
  std::optional<int64_t> bad_checkpoint;  // seq of the first checkpoint that does not match
  bool cut = false;          // records were removed from the end while the chain still counts them
  std::string message;       // one sentence
};

/// Never throws for a tampered or malformed journal: that is the report.
VerifyReport verify_journal(const SqliteJournalReader& reader, const VerifyOptions& options = {});

}  // namespace c3d::journal
