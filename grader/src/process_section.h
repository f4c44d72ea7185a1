#pragma once
// The "How it went" section of a student's report page: per user the process
// figures and an SVG timeline of commands, drags, menus and PIP errors; per
// task when its object was made and when it was first right.
#include <string>

#include "c3d/grader/process_metrics.h"

namespace c3d::grader {

/// An SVG strip over [from, to] session seconds: creating commands blue,
/// set/delete grey, undo/redo orange, drags green bars, menus opened purple,
/// PIP errors red (tall). Empty when the user did nothing.
std::string timeline_svg(const journal::UserActivity& user, double from, double to);

/// A user's self-checks in a line: "1: 0/1 done, 2: 1/1 done" ("not graded" for an answer without grades).
std::string check_answers_text(const std::vector<journal::CheckAnswer>& answers);

/// The section's HTML (a heading, a table per user with its timeline, a table
/// of the tasks).
std::string process_section_html(const ProcessMetrics& process);

}  // namespace c3d::grader
