#pragma once
// The exercise's own construction: the given commands and every task's
// reference construction, in one Construction that the grader moves to the
// positions of each trial (and of each state along a student's drag).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/vec.h"
#include "c3d/grader/exercise.h"

namespace c3d::grader {

/// Positions of the given free and glued points, in the given order.
using GivenPositions = std::vector<std::pair<std::string, Vec3>>;

/// Moves each point of `positions` (in order) in `c`; returns the ids that
/// could not be moved (deleted, or no longer a point). A glued point goes to
/// its object's point nearest the position.
std::vector<std::string> place_given(Construction& c, const GivenPositions& positions);

/// Current positions of `ids` in `c` (ids not live or undefined are skipped).
GivenPositions read_positions(const Construction& c, const std::vector<std::string>& ids);

class ReferenceScene {
 public:
  /// Builds the given commands and the tasks' references. Throws
  /// ExerciseError naming the command that is rejected.
  explicit ReferenceScene(const Exercise& exercise);
  ~ReferenceScene();

  const Construction& construction() const { return *construction_; }
  /// Given free and glued points (ops point and point_on), in given order.
  const std::vector<std::string>& movable_ids() const { return movable_; }
  /// Ids of the objects the given commands made, in order.
  const std::vector<std::string>& given_ids() const { return given_ids_; }
  /// Their positions as the exercise gives them.
  const GivenPositions& given_positions() const { return given_positions_; }

  /// Moves the given points to `positions`; returns their resulting positions
  /// (glued points land on their objects).
  GivenPositions place(const GivenPositions& positions);
  /// The task's reference value now (nullopt: undefined, or a fields task).
  std::optional<Value> reference(const Task& task) const;
  /// Why the task's reference is undefined now ("" when defined).
  std::string reference_reason(const Task& task) const;

 private:
  const Exercise& exercise_;
  std::unique_ptr<Construction> construction_;
  std::vector<std::string> movable_;
  std::vector<std::string> given_ids_;
  GivenPositions given_positions_;
};

}  // namespace c3d::grader
