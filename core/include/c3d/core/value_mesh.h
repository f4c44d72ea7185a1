#pragma once
// Triangles of a value's surface for a display that draws it itself (the
// classroom's browser client): a bounded surface's face or a solid's
// boundary, from OpenCASCADE's mesher (deterministic: same value, same mesh).
// OpenCASCADE's failures surface here as Undefined, so callers need not know
// its exception types.
#include "c3d/core/triangle_mesh.h"
#include "c3d/core/value.h"

namespace c3d {

/// True for values mesh_of_value meshes: bounded surfaces and solids.
bool has_mesh(const Value& value);

/// The mesh of a bounded surface or solid value with a chordal deflection
/// of `relative_deflection` times its box's diagonal, never below
/// `min_deflection` metres. Throws Undefined with a sentence for other
/// values, unbounded surfaces, and shapes the mesher fails on.
TriangleMesh mesh_of_value(const Value& value, double relative_deflection = 0.002,
                           double min_deflection = 2e-4);

}  // namespace c3d
