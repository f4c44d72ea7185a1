#include "self_check.h"

namespace c3d::classroom {

nlohmann::ordered_json check_answer(const grader::SessionResult& g, int64_t n) {
  nlohmann::ordered_json a{{"n", n}, {"graded", g.graded}};
  if (!g.graded) {
    a["error"] = g.error;
    return a;
  }
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const auto& t : g.tasks)
    tasks.push_back({{"name", t.name}, {"done", t.status == grader::TaskStatus::Correct}, {"note", t.note}});
  a["tasks"] = std::move(tasks);
  return a;
}

}  // namespace c3d::classroom
