#include "c3d/grader/session_verification.h"

#include <memory>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/record_digest.h"

namespace c3d::grader {

namespace {

/// Links checked before key_fits_links gives up: a journal signed with the
/// key matches at its first checkable link unless that very record was edited.
constexpr int kMaxLinksChecked = 64;

constexpr const char* kSynthesizer = "c3d-sim synth";

SessionVerification result(VerificationStatus status, std::string message,
                           std::optional<std::size_t> record = std::nullopt) {
  SessionVerification v;
  v.status = status;
  v.message = std::move(message);
  v.record = record;
  return v;
}

bool says_synthesized(const journal::SessionHeader& h) {
  const auto it = h.fields.find("generator");
  return it != h.fields.end() && it->is_string() && it->get<std::string>() == kSynthesizer;
}

SessionVerification verify_keyed(const journal::SqliteJournalReader& reader, const std::string& key) {
  journal::VerifyOptions options;
  options.key = key;
  const journal::VerifyReport rep = journal::verify_journal(reader, options);
  const bool synthesized = says_synthesized(reader.header());
  if (!rep.intact) {
    if (rep.cut) return result(VerificationStatus::Truncated, "records were cut from its end: " + rep.message);
    // Every digest after an edit fails, and so does every digest under
    // another key: the links that still continue each other tell them apart.
    if (key_fits_links(reader, key) == false)
      return result(VerificationStatus::OtherKey,
                    "it was signed with another key than the class key (no digest matches under it)");
    std::string where = rep.first_bad_record ? "at record " + std::to_string(*rep.first_bad_record)
                        : rep.bad_checkpoint ? "at the checkpoint of command " + std::to_string(*rep.bad_checkpoint)
                                             : "in its header";
    return result(VerificationStatus::Edited, "it was edited after recording, " + where + ": " + rep.message,
                  rep.first_bad_record);
  }
  if (synthesized)
    return result(VerificationStatus::Synthesized,
                  std::string("it was synthesized by ") + kSynthesizer +
                      " (signed with the class key, so a holder of the key imported it)");
  if (!rep.closed)
    return result(VerificationStatus::Truncated,
                  "it was not closed: the recording stopped without closing, or its end was cut off "
                  "(" + std::to_string(rep.records) + " records intact)");
  std::optional<journal::RecordingProvenance> provenance;
  try {
    provenance = journal::RecordingProvenance::from_header(reader.header());
  } catch (const journal::JournalError& e) {
    return result(VerificationStatus::NotRecorded, std::string("it is signed, but ") + e.what());
  }
  if (!provenance)
    return result(VerificationStatus::NotRecorded,
                  "it is signed with the class key, but its header names no recorder: it was made by an import "
                  "with the key, not recorded");
  SessionVerification v = result(VerificationStatus::Verified, "signed with the class key by " +
                                                                   provenance->recorder + " at " + provenance->place +
                                                                   ", started " + provenance->start_time);
  v.provenance = std::move(provenance);
  return v;
}

}  // namespace

std::string_view verification_name(VerificationStatus s) {
  switch (s) {
    case VerificationStatus::NotChecked: return "not checked";
    case VerificationStatus::Verified: return "verified";
    case VerificationStatus::NotSigned: return "not signed";
    case VerificationStatus::OtherKey: return "other key";
    case VerificationStatus::Edited: return "edited";
    case VerificationStatus::Truncated: return "truncated";
    case VerificationStatus::Synthesized: return "synthesized";
    case VerificationStatus::NotRecorded: return "not recorded";
    case VerificationStatus::Unreadable: return "unreadable";
  }
  return "?";
}

std::optional<bool> key_fits_links(const journal::SqliteJournalReader& reader, const std::string& key) {
  const journal::DigestChain chain(key);
  std::optional<journal::Digest> previous = reader.header_digest();
  std::optional<bool> fits;
  int checked = 0;
  std::string bytes;
  try {
    reader.for_each_stored(0, [&](std::size_t, const journal::Record& r, const journal::StoredDigest& stored) {
      if (previous) {
        bytes.clear();
        journal::append_canonical(bytes, r);
        if (stored.matches(chain.next(*previous, bytes))) {
          fits = true;
          return false;
        }
        fits = false;
        if (++checked >= kMaxLinksChecked) return false;
      }
      // A sample keeps 4 bytes of its digest: the next link cannot be checked from it.
      if (stored.length == stored.bytes.size()) previous = stored.bytes;
      else previous.reset();
      return true;
    });
  } catch (const journal::JournalError&) {
    // A malformed record ends the search; what was checked stands.
  }
  return fits;
}

SessionVerification verify_session(const journal::SqliteJournalReader& reader, const std::string& key) {
  try {
    const std::string algorithm = reader.digest_algorithm();
    if (algorithm != "hmac-sha-256") {
      if (says_synthesized(reader.header()))
        return result(VerificationStatus::Synthesized,
                      std::string("it was synthesized by ") + kSynthesizer + " (and is not signed)");
      return result(VerificationStatus::NotSigned,
                    "it is not signed: its chain is plain " + algorithm +
                        ", which anyone can recompute after editing (re-imported, or recorded without the class key)");
    }
    return verify_keyed(reader, key);
  } catch (const std::exception& e) {
    return result(VerificationStatus::Unreadable, std::string("it cannot be read: ") + e.what());
  }
}

SessionVerification verify_session(const std::string& path, const std::string& key) {
  try {
    if (!journal::is_sqlite_file(path)) {
      auto reader = journal::open_journal_reader(path);  // a JSON Lines session, or an error
      if (says_synthesized(reader->header()))
        return result(VerificationStatus::Synthesized,
                      std::string("it was synthesized by ") + kSynthesizer + " (and is not signed)");
      return result(VerificationStatus::NotSigned,
                    "it is not signed: a JSON Lines session carries no digest chain");
    }
    const journal::SqliteJournalReader reader(path);
    return verify_session(reader, key);
  } catch (const std::exception& e) {
    return result(VerificationStatus::Unreadable, std::string("it cannot be read: ") + e.what());
  }
}

}  // namespace c3d::grader
