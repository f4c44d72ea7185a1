#pragma once
// Mistake diagnosis: the student's object compared with the
// likely confusions of the task's concept, evaluated on the given objects in
// the given position: the other planes of the Frenet frame, curvature centre
// and Meusnier point, tangent / principal normal / binormal, the same object at
// another point of the curve, the radius 1/kappa of another point, the other
// handedness of a helix, translation for rotation sweeps and back.
#include <string>

#include "c3d/core/value.h"
#include "c3d/grader/exercise.h"

namespace c3d::grader {

/// A sentence ("this is the rectifying plane at P"), or "" when the object
/// is none of the known confusions.
std::string diagnose_confusion(const Exercise& exercise, const Task& task, const Value& student);

/// For a task with reference `fields`: a scalar that is the reciprocal of
/// the expected value. "" otherwise.
std::string diagnose_fields_confusion(const Task& task, const Value& student);

}  // namespace c3d::grader
