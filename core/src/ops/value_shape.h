#pragma once
// Internal: an OpenCASCADE shape for any geometric value, for the topological
// algorithms (distance, sections, booleans, export). Lines and planes are
// unbounded; they become a segment or square of half-size kUnboundedExtent.
#include <TopoDS_Shape.hxx>

#include "c3d/core/value.h"

namespace c3d::ops {

inline constexpr double kUnboundedExtent = 1000.0;  // metres

/// Throws Undefined for kinds without a shape (frame, curvatures, scalar).
TopoDS_Shape shape_of(const Value& v);

}  // namespace c3d::ops
