#pragma once
// Helpers of the grading-integrity tests: sessions written the way a
// recorder holding the class key writes them (a keyed chain and the header's
// provenance), re-imports, and the forgeries a student could make.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/recording_provenance.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"
#include "c3d/grader/exercise.h"

namespace c3d::grader::test {

inline const std::string kClassKey = "7f3a9c0e1b2d4f6a8c0e2b4d6f8a0c1e3b5d7f9a1c3e5b7d9f0a2c4e6b8d0f1a";
inline const std::string kOtherKey = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";

inline journal::RecordingProvenance provenance_for(const std::string& student) {
  journal::RecordingProvenance p;
  p.recorder = journal::recorder_name("c3d-ar run");
  p.place = "room 2.14";
  p.student = student;
  p.start_time = "2026-12-18T09:15:00Z";
  return p;
}

/// A command session of `exercise` with the answer commands after the given
/// ones, each with its state hash, one second apart; signed with `key` when
/// given, and with the recorder's provenance when `recorded`.
inline void write_journal(const std::string& path, const Exercise& exercise, const std::string& student,
                          const std::vector<std::string>& answer, const std::optional<std::string>& key,
                          bool recorded = true) {
  journal::SqliteJournalOptions options;
  options.key = key;
  journal::SqliteJournalWriter w(path, options);
  journal::SessionHeader h;
  h.fields["exercise"] = exercise.id;
  h.fields["student"] = student;
  if (recorded) provenance_for(student).to_header(h);
  w.write_header(h);
  std::vector<nlohmann::json> commands = exercise.given;
  for (const auto& a : answer) commands.push_back(nlohmann::json::parse(a));
  Construction c;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    c.apply(commands[i]);
    journal::CommandRecord r;
    r.t = static_cast<double>(i + 1);
    r.seq = static_cast<int64_t>(i + 1);
    r.command = nlohmann::ordered_json(commands[i]);
    r.hash = state_hash(c);
    w.append(r);
  }
  w.close();
}

/// `c3d journal import` of an exported session: the same header and records
/// under a fresh chain, keyed with `key` if given.
inline void reimport(const std::string& from, const std::string& to, const std::optional<std::string>& key) {
  const journal::SqliteJournalReader reader(from);
  journal::SqliteJournalOptions options;
  options.key = key;
  journal::SqliteJournalWriter w(to, options);
  journal::copy_journal(reader, w);
}

}  // namespace c3d::grader::test
