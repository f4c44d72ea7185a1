#pragma once
// Grading sessions against an exercise: replay (core's Replayer), find the
// student's objects of each task's kind, match them in the given position, in
// every seeded trial and at states sampled along the student's own drags.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/value.h"
#include "c3d/grader/exercise.h"
#include "c3d/grader/grade_result.h"
#include "c3d/grader/reference_scene.h"

namespace c3d::grader {

/// Bounds on an untrusted session. Work units are counted, not time, so the
/// same session is cut at the same place on every machine: one per command,
/// plus one per object it recomputes, plus one per live object for the final
/// state hash, plus the recomputations of trials and drag states.
struct GradeLimits {
  std::size_t max_records = 2'000'000;
  std::size_t max_commands = 50'000;
  std::size_t max_objects = 5'000;
  uint64_t max_work = 20'000'000;
  int max_drag_states = 16;  // states sampled along the drags of given points
};

/// One trial: positions of the given points and each task's reference there.
struct Trial {
  GivenPositions positions;
  std::vector<std::optional<Value>> references;  // per task (nullopt: undefined or a fields task)
};

/// An exercise with its trials worked out once for all sessions.
struct PreparedExercise {
  Exercise exercise;
  GivenPositions given_positions;
  std::vector<std::optional<Value>> given_references;  // per task
  std::vector<Trial> trials;
};

/// Draws the trials (seeded by the exercise's seed; a trial where some
/// reference is undefined is drawn again, up to 20 times).
PreparedExercise prepare_exercise(Exercise exercise);

/// Grades one session file (.jsonl or .sqlite). Never throws for a bad
/// session: a broken, hostile or unreadable one gives graded = false with
/// the reason. `final_state`, when given, receives the student's construction
/// in the given position (for pictures).
SessionResult grade_session(const PreparedExercise& exercise, const std::string& path,
                            const GradeLimits& limits = {},
                            std::shared_ptr<Construction>* final_state = nullptr);
/// The same for a journal already open (a session being recorded, a journal
/// in memory): `student` unless the header names one; path and digest empty.
SessionResult grade_journal(const PreparedExercise& exercise, const journal::JournalReader& reader,
                            const std::string& student, const GradeLimits& limits = {},
                            std::shared_ptr<Construction>* final_state = nullptr);

/// Grades the session only when it verifies under the class key
/// (session_verification.h); otherwise graded = false with the reason, and
/// the student named as the header claims. The result carries the verification.
SessionResult grade_verified_session(const PreparedExercise& exercise, const std::string& path,
                                     const std::string& key, const GradeLimits& limits = {},
                                     std::shared_ptr<Construction>* final_state = nullptr);

/// SHA-256 of the file's bytes, hexadecimal ("" for a file beyond the
/// grader's size bound or unreadable).
std::string session_file_digest(const std::string& path);

/// A result that could not be graded: score 0, every task missing with
/// `r.error` as its note.
void mark_not_graded(const Exercise& exercise, SessionResult& r);

}  // namespace c3d::grader
