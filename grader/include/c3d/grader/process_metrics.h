#pragma once
// How a student worked, beside what they made: per user of the session the
// activity from its records (time on task, commands, undos and redos, drags
// and their path, PIP errors, menus opened, idle time, a timeline:
// core/journal/activity.h), and per task of the exercise when the object the
// grader judged was made, when it got the definition that earned its points,
// the time spent on it and the commands in between. Computed by the grader
// while it replays (grade_session fills SessionResult::process); the
// activity alone, without grading, from records (activity_of_records) or a
// journal (core's interaction::session_activity).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/journal/activity.h"
#include "c3d/core/journal/records.h"

namespace c3d::grader {

struct TaskProcess {
  std::string task;
  /// Session time of the command that made the judged object (none: missing,
  /// or an object the given commands made).
  std::optional<double> made_t;
  /// A correct task: the time of the last command that defined the judged
  /// object (the one that made it, or a later `set` of it). From then on the
  /// task held, so this is when the student first reached a correct state
  /// that lasted.
  std::optional<double> correct_t;
  /// correct_t minus the time of the student's first command.
  std::optional<double> time_to_correct;
  /// From the previous task's object (made earlier), or the student's first
  /// command, to made_t; and the commands in that time.
  double time_on_task = 0;
  std::size_t commands = 0;
};

struct ProcessMetrics {
  double start = 0;  // time of the student's first command (after the given ones)
  std::vector<journal::UserActivity> users;
  std::vector<TaskProcess> tasks;  // the exercise's tasks, in order
};

/// {"start", "users": [activity_to_json], "tasks": [...]}; the users'
/// timelines only when `timeline`.
nlohmann::ordered_json process_to_json(const ProcessMetrics& p, bool timeline = false);

/// The activity of the records so far (no grading, no interaction layer): for
/// a live view of a session being recorded.
std::vector<journal::UserActivity> activity_of_records(const std::vector<journal::Record>& records,
                                                       const journal::ActivityOptions& options = {});

}  // namespace c3d::grader
