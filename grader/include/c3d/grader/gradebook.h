#pragma once
// The gradebook: one SQLite file holding students (from the
// session header's `student`), exercises (by id and file digest), gradings (one
// per c3d-grade run), attempts (one per session graded) and task results.
// Nothing is updated or deleted: re-grading adds a grading with new attempts,
// so the history stays; the class overview reads the latest attempt of each
// student and exercise. Schema in docs/grader.md "Gradebook".
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/grader/exercise.h"
#include "c3d/grader/grade_result.h"

namespace c3d::sql {
class Db;
}

namespace c3d::grader {

class GradebookError : public Error {
 public:
  explicit GradebookError(const std::string& message, int code = 0) : Error(message), code_(code) {}
  /// SQLite's extended result code when SQLite reported the failure, else 0.
  int code() const { return code_; }

 private:
  int code_;
};

/// How the attempt went (process metrics), over the session's users.
struct GradebookProcess {
  double time_on_task = 0, idle_time = 0;  // seconds
  int64_t commands = 0, undos = 0, redos = 0, drags = 0, pip_errors = 0;
  std::vector<journal::CheckAnswer> checks;  // the self-checks' answers (users in order, each by time)
};

/// One row of the class overview: a student's latest attempt at an exercise.
struct GradebookEntry {
  std::string student, exercise, title;
  int64_t grading = 0;       // the run that made it (1, 2, ...)
  int attempts = 0;          // how many times this student's sessions for it were graded
  bool graded = false;
  std::string error, session;
  double score = 0, max_score = 0;
  std::vector<std::pair<std::string, std::string>> tasks;  // name, status
  std::vector<std::string> notes;                          // per task
  /// How the session was verified (session_verification.h's names; "" for
  /// an attempt recorded before the gradebook kept it) and why.
  std::string verification, verification_message;
  std::optional<GradebookProcess> process;                 // none: not graded, or stored by an older c3d-grade
};

class Gradebook {
 public:
  /// Opens or creates the file. Throws GradebookError (not a gradebook, newer
  /// version, a file SQLite cannot read: then with SQLite's code).
  explicit Gradebook(const std::string& path);
  ~Gradebook();
  Gradebook(const Gradebook&) = delete;
  Gradebook& operator=(const Gradebook&) = delete;

  /// Stores one grading run (one transaction); returns its number.
  int64_t record(const Exercise& exercise, const std::vector<SessionResult>& results);
  /// The latest attempt per student and exercise, sorted by exercise, then student.
  std::vector<GradebookEntry> overview() const;
  /// Number of gradings stored.
  int64_t gradings() const;

 private:
  std::unique_ptr<sql::Db> db_;
};

/// `c3d-grade report`: the class overview of a gradebook as HTML in `dir`
/// (index.html). Throws GradebookError.
void write_gradebook_report(const std::string& gradebook_path, const std::string& dir);

}  // namespace c3d::grader
