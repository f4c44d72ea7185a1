#include "c3d/grader/grade_result.h"

namespace c3d::grader {

std::string_view status_name(TaskStatus s) {
  switch (s) {
    case TaskStatus::Correct: return "correct";
    case TaskStatus::Static: return "static";
    case TaskStatus::Wrong: return "wrong";
    case TaskStatus::Missing: return "missing";
  }
  return "missing";
}

bool SessionResult::all_correct() const {
  if (!graded) return false;
  for (const auto& t : tasks)
    if (t.status != TaskStatus::Correct) return false;
  return true;
}

}  // namespace c3d::grader
