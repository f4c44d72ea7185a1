#pragma once
// Sessions of one exercise that share more than chance allows
// (docs/grader.md "Copies"): the same file or records under another name, the same
// tracker samples (also replayed with a shifted clock), or the same commands
// with their numbers rounded. Two students who build the same construction
// share its operations, but not their pens' samples nor, to a millimetre, the
// numbers of the points they placed by hand. A finding is for the teacher to
// judge; it never changes a grade.
//
// Cost: one pass over each session (fingerprint_session), then per pair a
// merge of two sorted lists of window hashes and a lookup of commands by
// shape: O(n^2) pairs, each linear in the sessions' sizes.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/exercise.h"

namespace c3d::grader {

struct CopyOptions {
  std::size_t window = 8;              // consecutive samples of one device per window
  std::size_t window_sampling = 4;     // windows kept: those whose hash is 0 modulo this
  std::size_t min_shared_windows = 16;
  double min_shared_window_fraction = 0.5;  // of the smaller session's windows
  double number_tolerance = 2e-3;      // |a - b| <= tolerance * max(1, |a|, |b|): a rounded copy
  std::size_t min_shared_numbers = 4;
  double min_shared_number_fraction = 0.6;  // of the smaller session's telling numbers
};

/// What one session contributes to the comparison.
struct SessionFingerprint {
  std::string path, student;
  std::string file_digest;  // SHA-256 of the file
  /// Of every record's canonical bytes (times included), not the header: the
  /// same session in another store (re-imported) or under another name.
  uint64_t records_digest = 0;
  std::size_t records = 0;
  struct Window {
    uint64_t hash = 0;
    double t = 0;  // time of its first sample
  };
  std::vector<Window> windows;  // sorted by hash, distinct hashes
  struct Command {
    uint64_t shape = 0;            // the command with its floating-point numbers left out
    std::vector<double> numbers;   // those numbers, in document order
    std::size_t telling = 0;       // how many of them say something (not simple typed values)
    int64_t seq = 0;
  };
  std::vector<Command> commands;  // the student's (given commands left out)
  std::size_t telling_numbers = 0;
  std::string error;              // the session could not be read (then it is compared with nothing)
};

/// Reads a session (.sqlite or .jsonl). Never throws: an unreadable session
/// gets `error`. The exercise's given commands are left out of the commands.
SessionFingerprint fingerprint_session(const std::string& path, const Exercise& exercise,
                                       const CopyOptions& options = {});

struct CopyFinding {
  std::size_t first = 0, second = 0;  // positions in the list given to find_copies, first < second
  bool identical_file = false;
  bool identical_records = false;  // every record the same, times included (the header aside)
  std::size_t shared_windows = 0, windows = 0;  // windows: the smaller session's count
  /// The second session's clock minus the first's over the shared samples
  /// (their median), when it is not zero: a replay with a shifted clock.
  std::optional<double> time_shift;
  std::size_t shared_commands = 0;
  std::size_t shared_numbers = 0, numbers = 0;  // telling numbers within tolerance; the smaller count
  bool rounded = false;                         // some shared numbers are not equal, only close
  std::string description;                      // what they share, one sentence
};

/// Every pair that shares beyond chance, sorted by (first, second).
std::vector<CopyFinding> find_copies(const std::vector<SessionFingerprint>& sessions, const CopyOptions& options = {});

/// For the JSON result: [{"sessions": [a, b], "students": [..], "identical_file": .., ...}].
nlohmann::ordered_json copies_to_json(const std::vector<SessionFingerprint>& sessions,
                                      const std::vector<CopyFinding>& copies);
/// For the summary: a heading and one line per pair, or that none was found.
std::string copies_to_text(const std::vector<SessionFingerprint>& sessions, const std::vector<CopyFinding>& copies);

}  // namespace c3d::grader
