#pragma once
// Internal: the inputs shared by the operations at a surface point: the
// surface's jet at the given point, and a tangent direction given by a line or
// by a curve through the point.
#include "c3d/core/build_inputs.h"
#include "c3d/core/surface_geometry.h"

namespace c3d::ops {

/// Jet of the field "surface" (its face, for a solid) at the field "point".
/// Throws InputRejected if the point is not on the surface.
SurfaceJet jet_at_point(const BuildInputs& in);

/// The field "direction": a line's direction, or a curve's tangent at p.
/// Throws InputRejected if the curve does not pass through p.
Vec3 direction_at(const BuildInputs& in, const Vec3& p);

}  // namespace c3d::ops
