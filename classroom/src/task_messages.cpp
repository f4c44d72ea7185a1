#include "task_messages.h"

#include "c3d/grader/process_metrics.h"

namespace c3d::classroom {

nlohmann::ordered_json tasks_json(const grader::SessionResult& g) {
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const auto& t : g.tasks)
    tasks.push_back({{"name", t.name},
                     {"status", std::string(grader::status_name(t.status))},
                     {"points", t.points},
                     {"earned", t.earned},
                     {"note", t.note}});
  return {{"graded", g.graded}, {"error", g.error}, {"score", g.score}, {"max_score", g.max_score},
          {"tasks", std::move(tasks)}, {"process", grader::process_to_json(g.process)}};
}

nlohmann::ordered_json tasks_message(const grader::SessionResult& g) {
  nlohmann::ordered_json m{{"type", "tasks"}};
  m.update(tasks_json(g));
  return m;
}

}  // namespace c3d::classroom
