#pragma once
// Internal: intersections with closed forms (lines, planes, spheres). Each
// returns the parts in a fixed order; an empty list means "they do not meet".
#include <vector>

#include "c3d/core/value.h"

namespace c3d::ops {

/// Intersection point of two coplanar, non-parallel lines; throws Undefined
/// (parallel or skew) otherwise.
Vec3 intersect_lines(const LineValue& l1, const LineValue& l2);

/// The parts of a closed-form pair, or nullopt if the pair has no closed form.
std::optional<std::vector<Value>> intersect_analytic(const Value& a, const Value& b);

}  // namespace c3d::ops
