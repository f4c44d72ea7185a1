#pragma once
// Internal: every part of the intersection of two objects, in the documented
// order (docs/language.md "Intersections"). Shared by intersect and slice.
#include <vector>

#include "c3d/core/value.h"

namespace c3d::ops {

std::vector<Value> intersection_parts(const Value& a, const Value& b);

}  // namespace c3d::ops
