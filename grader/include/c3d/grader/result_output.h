#pragma once
// The three forms of a grading run: a readable summary for the terminal, the
// full result as JSON (--json), and JUnit XML (--junit, one test case per
// session and task). All are functions of the results only: same results,
// same bytes.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/grader/exercise.h"
#include "c3d/grader/grade_result.h"

namespace c3d::grader {

nlohmann::ordered_json task_to_json(const TaskResult& t);
nlohmann::ordered_json session_to_json(const SessionResult& s);
nlohmann::ordered_json results_to_json(const Exercise& exercise, const std::vector<SessionResult>& results);
std::string results_to_junit(const Exercise& exercise, const std::vector<SessionResult>& results);
std::string results_to_text(const Exercise& exercise, const std::vector<SessionResult>& results);

/// "0.00123" style: a number with 3 significant digits for people.
std::string short_number(double v);

}  // namespace c3d::grader
