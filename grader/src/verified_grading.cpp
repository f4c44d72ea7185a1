// Grading under the class key: a session is graded only when it verifies
// (session_verification.h); any other is reported with the reason, never
// replayed, so nothing a forged session holds reaches the grader's scores.
#include <filesystem>

#include "c3d/core/journal/journal_open.h"
#include "c3d/grader/grading.h"

namespace c3d::grader {

namespace {

/// Who the session says it is of: the header's "student", else the file's name.
std::string claimed_student(const std::string& path) {
  std::string student = std::filesystem::path(path).stem().string();
  try {
    const auto header = journal::open_journal_reader(path)->header();
    if (auto it = header.fields.find("student");
        it != header.fields.end() && it->is_string() && !it->get<std::string>().empty())
      student = it->get<std::string>();
  } catch (const std::exception&) {
    // An unreadable session keeps its file's name; the verification says why.
  }
  return student;
}

}  // namespace

SessionResult grade_verified_session(const PreparedExercise& exercise, const std::string& path, const std::string& key,
                                     const GradeLimits& limits, std::shared_ptr<Construction>* final_state) {
  SessionVerification verification = verify_session(path, key);
  if (verification.verified()) {
    SessionResult r = grade_session(exercise, path, limits, final_state);
    r.verification = std::move(verification);
    return r;
  }
  SessionResult r;
  r.path = path;
  r.student = claimed_student(path);
  r.max_score = exercise.exercise.max_score();
  r.session_digest = session_file_digest(path);
  r.error = verification.message;
  r.verification = std::move(verification);
  mark_not_graded(exercise.exercise, r);
  if (final_state) final_state->reset();
  return r;
}

}  // namespace c3d::grader
