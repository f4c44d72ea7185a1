#pragma once
// Grading a class: the session files of the arguments (files, or folders of
// .jsonl / .sqlite files, sorted by name), graded in parallel, results in the
// order of the files whatever the threads do.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/grader/grading.h"

namespace c3d::grader {

/// A session argument that does not exist or holds no session.
class SessionPathError : public Error {
 public:
  using Error::Error;
};

/// Files as given, folders expanded to their .jsonl and .sqlite files
/// (not recursive), sorted by name. Throws SessionPathError.
std::vector<std::string> collect_sessions(const std::vector<std::string>& arguments);

struct BatchOptions {
  int threads = 2;
  GradeLimits limits;
  /// The class key: only sessions that verify under it are graded
  /// (session_verification.h); without it nothing is checked.
  std::optional<std::string> key;
  /// Called (from any thread, serialized) after each session with the count done.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// With a key, a session that does not verify is not graded (graded = false,
/// the error saying why). `finals`, when given, receives each student's construction in the given
/// position (null for a session that was not graded), for the report's pictures.
std::vector<SessionResult> grade_batch(const PreparedExercise& exercise, const std::vector<std::string>& sessions,
                                       const BatchOptions& options = {},
                                       std::vector<std::shared_ptr<Construction>>* finals = nullptr);

}  // namespace c3d::grader
