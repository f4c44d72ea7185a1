#include "c3d/grader/process_metrics.h"

namespace c3d::grader {

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json process_to_json(const ProcessMetrics& p, bool timeline) {
  nlohmann::ordered_json users = nlohmann::ordered_json::array();
  for (const auto& u : p.users) users.push_back(journal::activity_to_json(u, timeline));
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const auto& t : p.tasks)
    tasks.push_back({{"task", t.task},
                     {"made_t", optional_number(t.made_t)},
                     {"correct_t", optional_number(t.correct_t)},
                     {"time_to_correct", optional_number(t.time_to_correct)},
                     {"time_on_task", t.time_on_task},
                     {"commands", t.commands}});
  return {{"start", p.start}, {"users", std::move(users)}, {"tasks", std::move(tasks)}};
}

std::vector<journal::UserActivity> activity_of_records(const std::vector<journal::Record>& records,
                                                       const journal::ActivityOptions& options) {
  journal::ActivityCounter counter(options);
  for (const auto& r : records) counter.add(r);
  return counter.users();
}

}  // namespace c3d::grader
