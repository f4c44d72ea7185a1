#pragma once
// Internal: running an object's builder and turning every way it can fail
// into an undefined evaluation with a reason. The construction and the
// scratch evaluations of a locus share it, so that an object means the same
// in both.
#include "c3d/core/build_inputs.h"
#include "c3d/core/object.h"

namespace c3d {

/// Runs def's builder on `inputs` and stores the value (and its kind) in
/// `out`, or leaves `out` undefined with the reason. InputRejected passes
/// through (the caller decides whether it rejects a command).
void build_evaluation(const Definition& def, const BuildInputs& inputs, Evaluation& out);

}  // namespace c3d
