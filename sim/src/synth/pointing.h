#pragma once
// Internal: where a person can point at an object so that the pen picks it:
// candidate tip positions on its geometry, tried in order until the layer's
// picking answers with the object.
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/value.h"

namespace c3d::sim::synth::detail {

/// Points on an object's geometry, the most natural first (the middle of a
/// segment, of a curve's parameter range, ...).
std::vector<Vec3> candidate_tips(const Value& v);

class Performer;

/// A tip position at which `user`'s pen picks object `id` (and that is not at
/// any PIP), or nullopt. In desktop mode positions are on the virtual pen's grid.
std::optional<Vec3> tip_for(Performer& p, int64_t user, const std::string& id);

}  // namespace c3d::sim::synth::detail
