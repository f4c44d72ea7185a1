#pragma once
// The exercise self-test (STACK's question tests): a session that solves the
// exercise by its reference constructions must grade `correct`, one that
// places each answer by eye must grade `static`.
#include <string>
#include <vector>

#include "c3d/grader/grading.h"

namespace c3d::grader {

struct SelftestResult {
  bool passed = false;
  std::vector<std::string> findings;  // one line per task and session
  SessionResult constructed, placed;
  /// The reference performed with pen and PIP by sim's synthesizer (when it can be).
  SessionResult performed;
  bool has_performed = false;
};

/// Writes `<dir>/constructed.jsonl` and `<dir>/placed.jsonl` (command
/// sessions) and `<dir>/performed.sqlite` (the reference construction
/// performed with pen and PIP by sim's synthesizer: samples and the commands
/// they give), grades them and compares with what they must give.
SelftestResult run_selftest(const PreparedExercise& exercise, const std::string& dir);

}  // namespace c3d::grader
