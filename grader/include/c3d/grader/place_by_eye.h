#pragma once
// An answer "placed by eye": free points at the reference's numbers and an
// object of the same kind built from them only, so that it matches in the
// given position but follows nothing. Used by the exercise self-test and by
// the bundled "placed" sessions.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/value.h"

namespace c3d::grader {

/// Commands making free points `<id>_1`, `<id>_2`, ... and finally the object
/// `id`, of the value's kind and with its fields: a point at it; a line or
/// plane through free points on it; a circle through three of its points; an
/// ellipse from centre and vertices; a sphere about a free centre; a frame on
/// a helix (or circle) with the frame's curvature and torsion; curvatures on
/// a biquadratic patch z = (k1 x^2 + k2 y^2) / 2; a distance for a positive
/// scalar; an interpolating curve or surface through sampled points. Throws
/// c3d::Error for what has no such form (a negative scalar, a solid).
std::vector<nlohmann::json> commands_placing(const Value& value, const std::string& id);

}  // namespace c3d::grader
