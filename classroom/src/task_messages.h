#pragma once
// Internal: a live grading as the "tasks" message and as the teacher's list.
#include <nlohmann/json.hpp>

#include "c3d/grader/grade_result.h"

namespace c3d::classroom {

/// {"graded", "error", "score", "max_score", "tasks": [{name, status, points, earned, note}],
/// "process": the process metrics (grader/process_metrics.h) per user and task}.
nlohmann::ordered_json tasks_json(const grader::SessionResult& grade);
/// The same with "type": "tasks".
nlohmann::ordered_json tasks_message(const grader::SessionResult& grade);

}  // namespace c3d::classroom
