#pragma once
// What grading one session gives: per task the status (exercise.md "Outcome
// of a task"), the judged object, the error, trials and drag states held,
// and a diagnosis note; per session the score or why it could not be graded.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/session_verification.h"
#include "c3d/grader/process_metrics.h"

namespace c3d::grader {

enum class TaskStatus { Correct, Static, Wrong, Missing };
std::string_view status_name(TaskStatus s);

/// The first state along the student's drags where the judged object did not match.
struct DragFailure {
  double t = 0;
  int64_t seq = 0;
  std::string moved;  // the given point being dragged
};

struct TaskResult {
  std::string name;
  double points = 0, earned = 0;
  TaskStatus status = TaskStatus::Missing;
  std::string object_id;         // the judged object ("" when missing)
  nlohmann::ordered_json command;  // the command that made it (null when missing)
  double error = 0;              // in the given position: the worst field's |a - b|
  std::string field;             // that field
  int trials = 0, trials_held = 0;
  int drag_states = 0, drag_held = 0;  // states along the student's drags where the object existed
  std::optional<DragFailure> drag_failure;
  std::string note;              // diagnosis ("this is the rectifying plane at P")
};

struct SessionResult {
  std::string path;
  std::string student;           // header "student", else the file name
  bool graded = false;           // false: broken, hostile or unreadable (see error)
  std::string error;
  std::vector<std::string> warnings;
  /// Each use of an operation or tool the exercise forbids ("command 7 uses 'midpoint', ...").
  std::vector<std::string> forbidden;
  double score = 0, max_score = 0;
  std::size_t records = 0, commands = 0;
  uint64_t work = 0;             // work units spent (docs/grader.md "Untrusted sessions")
  std::vector<TaskResult> tasks;
  std::string session_digest;    // SHA-256 of the file
  SessionVerification verification;  // against the class key (not checked without one)
  ProcessMetrics process;        // how the student worked (empty when not graded)

  bool all_correct() const;
};

}  // namespace c3d::grader
