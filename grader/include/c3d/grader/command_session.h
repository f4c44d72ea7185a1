#pragma once
// Sessions of commands only (session.md allows them): the exercise's given
// commands, then a student's commands, written with core's journal writers
// (.jsonl: the canonical interchange lines; .sqlite: the journal) with the
// state hash after every command, as a recording would have it. Times are
// made up deterministically: 1 s between commands, 0.05 s between the moves
// of one drag.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/exercise.h"

namespace c3d::grader {

/// Writes `path` (.sqlite or anything else as JSON Lines). The header holds
/// `student` and `exercise`. Throws c3d::Error if a command is rejected (the
/// message names it) or the file cannot be written.
void write_command_session(const std::string& path, const Exercise& exercise, const std::string& student,
                           const std::vector<nlohmann::json>& student_commands);

}  // namespace c3d::grader
