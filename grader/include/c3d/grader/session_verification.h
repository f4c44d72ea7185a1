#pragma once
// Whether a session is what a recorder holding the class key wrote
// (docs/grader.md "Signed sessions"): its digest chain verifies under the key
// (HMAC-SHA256, docs/journal.md "Digest chain"), it was closed, and its header
// names the recorder that made it. Anything a student could have produced or
// edited without the key fails one of these, and the grader does not grade it.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "c3d/core/journal/recording_provenance.h"
#include "c3d/core/journal/sqlite_journal.h"

namespace c3d::grader {

enum class VerificationStatus {
  NotChecked,   // no key was given: nothing was checked
  Verified,     // signed with the key, intact, closed, made by a recorder
  NotSigned,    // no keyed chain: JSON Lines, or a plain SHA-256 chain anyone can recompute
  OtherKey,     // signed, but with another key
  Edited,       // signed with the key, but a record, the header or a checkpoint changed since
  Truncated,    // signed and intact as far as it goes, but not closed, or its end was cut off
  Synthesized,  // the header says c3d-sim synth made it
  NotRecorded,  // signed with the key, but its header names no recorder (an import by a key holder)
  Unreadable,   // not a session file at all
};

/// "not checked", "verified", "not signed", "other key", "edited",
/// "truncated", "synthesized", "not recorded", "unreadable".
std::string_view verification_name(VerificationStatus s);

struct SessionVerification {
  VerificationStatus status = VerificationStatus::NotChecked;
  /// Edited: the first record that does not match (nullopt: the header or a checkpoint).
  std::optional<std::size_t> record;
  /// One sentence for the teacher.
  std::string message;
  /// Verified: the recorder, place, student and start time, under the chain.
  std::optional<journal::RecordingProvenance> provenance;

  bool verified() const { return status == VerificationStatus::Verified; }
};

/// Checks the session file at `path` against the class key. Never throws for
/// a bad session: that is the result.
SessionVerification verify_session(const std::string& path, const std::string& key);

/// The same for an open SQLite journal.
SessionVerification verify_session(const journal::SqliteJournalReader& reader, const std::string& key);

/// Whether the stored digests continue each other under `key` anywhere: some
/// record's stored digest equals F(its predecessor's stored digest || the
/// record). A journal signed with another key has no such record; one signed
/// with this key and then edited still has them around the edit. nullopt
/// when the journal holds nothing to check (no records).
std::optional<bool> key_fits_links(const journal::SqliteJournalReader& reader, const std::string& key);

}  // namespace c3d::grader
