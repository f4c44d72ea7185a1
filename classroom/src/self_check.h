#pragma once
// Internal: a grading as the answer to a self-check (InteractionLayer::answer_check).
#include <cstdint>

#include <nlohmann/json.hpp>

#include "c3d/grader/grade_result.h"

namespace c3d::classroom {

/// {"n", "graded", "error"?, "tasks": [{"name", "done", "note"}]}: a task is
/// done when it is correct (a placed object is not yet done); the note is the
/// grader's diagnosis, the hint.
nlohmann::ordered_json check_answer(const grader::SessionResult& grade, int64_t n);

}  // namespace c3d::classroom
