#pragma once
// Internal: the binary geometry frame (docs/classroom.md): little-endian,
// u32 magic, u32 rev, u16 id length, u16 part count, the id padded to 4
// bytes, then parts of u32 kind, u32 vertex count, u32 index count, f32
// positions, f32 normals and u32 indices (triangles only).
#include <cstdint>
#include <string>
#include <vector>

#include "c3d/core/triangle_mesh.h"
#include "c3d/core/vec.h"

namespace c3d::classroom::detail {

enum class PartKind : uint32_t { Triangles = 1, LineStrip = 2, LineLoop = 3 };

class GeometryFrameWriter {
 public:
  GeometryFrameWriter(const std::string& id, uint32_t rev);
  void add_mesh(const TriangleMesh& mesh);
  void add_polyline(const std::vector<Vec3>& points, bool closed);
  /// The frame (the part count filled in).
  std::string finish();

 private:
  void u32(uint32_t v);
  void f32(double v);
  std::string out_;
  uint16_t parts_ = 0;
  std::size_t parts_at_ = 0;
};

}  // namespace c3d::classroom::detail
