#pragma once
// The exercise self-test (STACK's question tests): a session that solves the
// exercise by its reference constructions must grade `correct`, one that
// places each answer by eye must grade `static` (issue 7, item 6).
#include <string>
#include <vector>

#include "c3d/grader/grading.h"

namespace c3d::grader {

struct SelftestResult {
  bool passed = false;
  std::vector<std::string> findings;  // one line per task and session
  SessionResult constructed, placed;
};

/// Writes `<dir>/constructed.jsonl` and `<dir>/placed.jsonl` (command
/// sessions), grades them and compares with what they must give.
SelftestResult run_selftest(const PreparedExercise& exercise, const std::string& dir);

}  // namespace c3d::grader
