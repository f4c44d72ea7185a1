#pragma once
// An exercise (shared/spec/exercise.md): the given commands a student starts
// from, the tasks with their reference (a construction or numeric fields),
// tolerances, and the given points the grader moves in seeded trials.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/errors.h"
#include "c3d/core/kind.h"

namespace c3d::grader {

/// A bad exercise file: what is wrong and where ("tasks[1].expect: ...").
class ExerciseError : public Error {
 public:
  using Error::Error;
};

/// |a - b| <= absolute or |a - b| <= relative * |b|.
struct Tolerance {
  double absolute = 1e-3;  // metres (or the field's unit)
  double relative = 1e-3;
};

struct Task {
  std::string name;
  double points = 1;
  /// Reference construction: commands evaluated on the given objects; the
  /// last one makes the reference object (`reference_id`). Empty for a task
  /// with `fields`.
  std::vector<nlohmann::json> expect;
  std::string reference_id;
  /// The reference object's kind (from `kind`, or from the reference's op).
  Kind kind = Kind::Point;
  /// Reference values for a task with `fields` (checked in the given position only).
  nlohmann::json fields = nlohmann::json::object();
  Tolerance tolerance;
  bool has_expect() const { return !expect.empty(); }
};

struct Vary {
  std::string id;
  double within = 0;  // metres
};

/// The self-check (docs/grader.md "Self-check"): whether Check on the PIP is
/// offered in a session of the exercise, and how many checks a student has.
struct SelfCheck {
  bool allowed = false;
  int64_t max_checks = 0;  // 0: no limit
};

struct Exercise {
  std::string id;     // "exercise"
  std::string title;
  std::vector<nlohmann::json> given;
  std::vector<std::string> given_ids;  // ids of the objects the given commands create, in order
  /// Operations and user tools the student may not use ("forbid"); the
  /// grader reports each use (docs/grader.md "User tools and forbidden operations").
  std::vector<std::string> forbidden_ops;
  std::vector<Task> tasks;
  Tolerance tolerance;
  std::vector<Vary> vary;
  int trials = 0;
  uint64_t seed = 1;
  SelfCheck self_check;
  std::string source_digest;  // SHA-256 of the file's bytes (gradebook)

  double max_score() const;
};

/// Parses and checks an exercise: the given commands must build, each
/// reference must be defined in the given position, every vary id must be a
/// given free or glued point. Throws ExerciseError.
Exercise parse_exercise(const nlohmann::json& document);
/// Reads a file (at most 4 MiB). Throws ExerciseError naming the file.
Exercise load_exercise(const std::string& path);

}  // namespace c3d::grader
