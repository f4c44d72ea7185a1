#pragma once
// Triangle meshes of objects, from OpenCASCADE's mesher: for export now, for
// the renderer later. Deterministic (same shape, same mesh).
#include <array>
#include <cstdint>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/vec.h"

class TopoDS_Shape;

namespace c3d {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // per vertex, unit
  std::vector<std::array<uint32_t, 3>> triangles;
  void append(const TriangleMesh& other);
};

/// Meshes the faces of a shape with a chordal deflection in metres.
TriangleMesh triangulate(const TopoDS_Shape& shape, double deflection);

/// The shape of every defined, visible object that has one (curves, surfaces,
/// solids; points and unbounded lines/planes are left out), in creation order.
TopoDS_Shape construction_shape(const Construction& c);

}  // namespace c3d
