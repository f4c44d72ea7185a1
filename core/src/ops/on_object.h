#pragma once
// Internal: locating a given point on a curve or surface, for the operations
// that take "a curve and a point on it".
#include <string>

#include "c3d/core/value.h"

namespace c3d::ops {

/// Tolerance of "on the object": 1e-7 of the model's size (at least 1e-7 m).
double on_object_tolerance(const BBox& box);

/// Parameter of p on the curve. Throws InputRejected ("point 'P' is not on
/// the curve 'c' (it is 0.25 m away)") if p is farther than the tolerance.
double parameter_on_curve(const CurveGeometry& c, const Vec3& p, const std::string& point_id,
                          const std::string& curve_id);

struct SurfacePoint {
  SurfacePtr surface;  // for a solid: the face the point is on
  Vec2 uv;
};

/// The surface (face) and parameters of p. Throws InputRejected if p is not on it.
SurfacePoint locate_on_surface(const Value& surface, const Vec3& p, const std::string& point_id,
                               const std::string& surface_id);

}  // namespace c3d::ops
