#include "c3d/grader/reference_scene.h"

#include "c3d/core/errors.h"

namespace c3d::grader {

std::vector<std::string> place_given(Construction& c, const GivenPositions& positions) {
  std::vector<std::string> failed;
  for (const auto& [id, p] : positions) {
    auto o = c.find(id);
    if (!o || !o->definition.op->move) {  // free and glued points: what the registry gives a mover
      failed.push_back(id);
      continue;
    }
    // A point already there is left alone: moving it would recompute all that
    // depends on it (intersections, sweeps) for nothing.
    if (o->evaluation.defined())
      if (const auto* now = std::get_if<PointValue>(&*o->evaluation.value); now && now->point == p) continue;
    try {
      c.apply({{"op", "move"}, {"id", id}, {"to", {p.x(), p.y(), p.z()}}});
    } catch (const Error&) {
      failed.push_back(id);
    }
  }
  return failed;
}

GivenPositions read_positions(const Construction& c, const std::vector<std::string>& ids) {
  GivenPositions out;
  for (const auto& id : ids) {
    auto o = c.find(id);
    if (!o || !o->evaluation.defined()) continue;
    if (const auto* p = std::get_if<PointValue>(&*o->evaluation.value)) out.emplace_back(id, p->point);
  }
  return out;
}

ReferenceScene::ReferenceScene(const Exercise& exercise)
    : exercise_(exercise), construction_(std::make_unique<Construction>()) {
  Construction& c = *construction_;
  for (std::size_t i = 0; i < exercise.given.size(); ++i) {
    const auto& command = exercise.given[i];
    try {
      auto outcome = c.apply(command);
      if (command.value("op", "") == "define_tool") continue;  // a tool the exercise ships
      if (outcome.id.empty() || !c.find(outcome.id))
        throw ExerciseError("given[" + std::to_string(i) + "]: a given command must create an object or define a tool");
      given_ids_.push_back(outcome.id);
      // Free and glued points: the operations the registry gives a mover.
      if (c.find(outcome.id)->definition.op->move) movable_.push_back(outcome.id);
    } catch (const ExerciseError&) {
      throw;
    } catch (const Error& e) {
      throw ExerciseError("given[" + std::to_string(i) + "]: " + e.what());
    }
  }
  for (std::size_t t = 0; t < exercise.tasks.size(); ++t) {
    const Task& task = exercise.tasks[t];
    for (std::size_t k = 0; k < task.expect.size(); ++k) {
      nlohmann::json command = task.expect[k];
      if (k + 1 == task.expect.size() && !command.contains("id")) command["id"] = task.reference_id;
      try {
        auto outcome = c.apply(command);
        if (k + 1 == task.expect.size() && outcome.id != task.reference_id)
          throw ExerciseError("the last command must create the reference object");
      } catch (const Error& e) {
        throw ExerciseError("tasks[" + std::to_string(t) + "].expect[" + std::to_string(k) + "]: " + e.what());
      }
    }
  }
  given_positions_ = read_positions(c, movable_);
}

ReferenceScene::~ReferenceScene() = default;

GivenPositions ReferenceScene::place(const GivenPositions& positions) {
  place_given(*construction_, positions);
  return read_positions(*construction_, movable_);
}

std::optional<Value> ReferenceScene::reference(const Task& task) const {
  if (!task.has_expect()) return std::nullopt;
  auto o = construction_->find(task.reference_id);
  if (!o || !o->evaluation.defined()) return std::nullopt;
  return *o->evaluation.value;
}

std::string ReferenceScene::reference_reason(const Task& task) const {
  auto o = construction_->find(task.reference_id);
  if (!o) return "no reference object";
  return o->evaluation.defined() ? "" : o->evaluation.reason;
}

}  // namespace c3d::grader
