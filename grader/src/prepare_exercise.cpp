#include <algorithm>

#include "c3d/grader/grading.h"
#include "c3d/core/seeded_random.h"

namespace c3d::grader {

namespace {

constexpr int kMaxDraws = 20;

Vec3 position_of(const GivenPositions& positions, const std::string& id) {
  for (const auto& [pid, p] : positions)
    if (pid == id) return p;
  return Vec3::Zero();
}

}  // namespace

PreparedExercise prepare_exercise(Exercise exercise) {
  PreparedExercise out;
  ReferenceScene scene(exercise);
  out.given_positions = scene.given_positions();
  for (const Task& t : exercise.tasks) out.given_references.push_back(scene.reference(t));
  SeededRandom random(exercise.seed);
  const bool any_expect = std::any_of(exercise.tasks.begin(), exercise.tasks.end(),
                                      [](const Task& t) { return t.has_expect(); });
  if (!exercise.vary.empty() && any_expect) {
    for (int trial = 0; trial < exercise.trials; ++trial) {
      Trial best;
      for (int draw = 0; draw < kMaxDraws; ++draw) {
        scene.place(out.given_positions);
        GivenPositions targets;
        for (const Vary& v : exercise.vary)
          targets.emplace_back(v.id, position_of(out.given_positions, v.id) + random.in_ball(v.within));
        Trial t;
        scene.place(targets);
        t.positions = scene.place({});  // read back: glued points sit on their objects
        bool all_defined = true;
        for (const Task& task : exercise.tasks) {
          t.references.push_back(scene.reference(task));
          if (task.has_expect() && !t.references.back()) all_defined = false;
        }
        best = std::move(t);
        if (all_defined) break;
      }
      out.trials.push_back(std::move(best));
    }
    scene.place(out.given_positions);
  }
  out.exercise = std::move(exercise);
  return out;
}

}  // namespace c3d::grader
