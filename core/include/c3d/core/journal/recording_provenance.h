#pragma once
// Who recorded a session, where, for whom and when (docs/journal.md
// "Provenance"): fields of the session header that a recorder writes and a
// signed chain covers, so a grader holding the class key can trust them.
// Every front end that records (c3d-ar run, the classroom server) writes them
// through this one helper, so the grader reads one set of names.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "c3d/core/journal/records.h"

namespace c3d::journal {

struct RecordingProvenance {
  /// The recording program and its version: "c3d-ar run 0.1.0", "c3d-class serve 0.1.0".
  std::string recorder;
  /// The room or machine the session was recorded in.
  std::string place;
  /// Who made the session (session.md's header "student"); absent in a
  /// room of several users, whose names sit in the header's "users".
  std::optional<std::string> student;
  /// When the recording started, ISO 8601 in UTC ("2026-12-18T11:52:13Z",
  /// optionally with fractions of a second). The live front end reads its
  /// clock once and journals this; nothing else in a session reads a clock.
  std::string start_time;

  /// Writes "recorder", "place", "start_time" and (if set) "student" into the
  /// header's fields, replacing what they held.
  void to_header(SessionHeader& header) const;
  /// The provenance a header names, or nullopt when it names no recorder (a
  /// session not made by a recorder: typed, synthesized, imported). Throws
  /// JournalError naming the field when one is present but malformed (the
  /// header is untrusted input).
  static std::optional<RecordingProvenance> from_header(const SessionHeader& header);
};

/// "PROGRAM VERSION" with this build's version: recorder_name("c3d-ar run")
/// is "c3d-ar run 0.1.0".
std::string recorder_name(std::string_view program);

/// A time as ISO 8601 in UTC to the second ("2026-12-18T11:52:13Z").
std::string format_utc_time(std::chrono::system_clock::time_point t);

/// Whether `text` is an ISO 8601 UTC time of the form above (with optional
/// fractions of a second), with a valid date and time of day.
bool is_utc_time(std::string_view text);

}  // namespace c3d::journal
