#pragma once
// Internal: where a curve meets a plane, from the curve's own jets.
#include <optional>
#include <vector>

#include "c3d/core/value.h"

namespace c3d::ops {

/// The points where `curve` crosses or touches the plane: the roots of
/// f(t) = n . (c(t) - p), bracketed between samples (sign changes, and the
/// minima of |f| where the curve only touches) and polished by Newton kept
/// inside its bracket, so each is exact to rounding. A curve lying in the
/// plane is its own intersection. nullopt for an unbounded curve (its roots
/// cannot be bracketed by sampling).
std::optional<std::vector<Value>> intersect_curve_plane(const Value& curve, const PlaneValue& plane);

}  // namespace c3d::ops
