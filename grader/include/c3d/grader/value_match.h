#pragma once
// Whether a student's object agrees with a reference (exercise.md
// "matches"): same kind, every field of the kind within the tolerance,
// directions and normals up to sign. docs/grader.md "Matching" lists the
// fields per kind and what the grader adds (lines and planes as point sets,
// the shape of curves and surfaces).
#include <limits>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/core/value.h"
#include "c3d/grader/exercise.h"

namespace c3d::grader {

struct MatchResult {
  bool matches = false;
  /// The field with the largest error relative to its tolerance, and that
  /// field's absolute error (|a - b|, a distance for vectors).
  std::string worst_field;
  double error = std::numeric_limits<double>::infinity();
  /// max over fields of error / (absolute + relative * |reference|): <= 1 matches.
  double score = std::numeric_limits<double>::infinity();
  /// Why it cannot match at all ("a circle, not a line"; "undefined: ...").
  std::string mismatch;
};

/// Compares two values of any kind (different kinds never match).
MatchResult match_values(const Value& student, const Value& reference, const Tolerance& tol);

/// Compares a value with reference field values given as JSON (a task's
/// `fields`: {"radius": 4.25, "center": [0, 0, 1]}); only the fields given are
/// compared. Throws ExerciseError for a field the kind does not have.
MatchResult match_fields(const Value& student, Kind kind, const nlohmann::json& fields,
                         const Tolerance& tol);

}  // namespace c3d::grader
