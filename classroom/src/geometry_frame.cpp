#include "geometry_frame.h"

#include <algorithm>
#include <cstring>

#include "c3d/classroom/object_drawing.h"

namespace c3d::classroom::detail {

// Every platform this builds on is little-endian; the frame's byte order is
// the memory order.
static_assert(sizeof(float) == 4);

GeometryFrameWriter::GeometryFrameWriter(const std::string& id, uint32_t rev) {
  u32(kGeometryMagic);
  u32(rev);
  const uint16_t n = static_cast<uint16_t>(std::min<std::size_t>(id.size(), 65535));
  out_.append(reinterpret_cast<const char*>(&n), 2);
  parts_at_ = out_.size();
  out_.append(2, '\0');
  out_.append(id, 0, n);
  out_.append((4 - out_.size() % 4) % 4, '\0');
}

void GeometryFrameWriter::u32(uint32_t v) { out_.append(reinterpret_cast<const char*>(&v), 4); }

void GeometryFrameWriter::f32(double v) {
  const float f = static_cast<float>(v);
  out_.append(reinterpret_cast<const char*>(&f), 4);
}

void GeometryFrameWriter::add_mesh(const TriangleMesh& mesh) {
  u32(static_cast<uint32_t>(PartKind::Triangles));
  u32(static_cast<uint32_t>(mesh.vertices.size()));
  u32(static_cast<uint32_t>(mesh.triangles.size() * 3));
  out_.reserve(out_.size() + mesh.vertices.size() * 24 + mesh.triangles.size() * 12);
  for (const auto& v : mesh.vertices) f32(v.x()), f32(v.y()), f32(v.z());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3 n = i < mesh.normals.size() ? mesh.normals[i] : Vec3::UnitZ();
    f32(n.x()), f32(n.y()), f32(n.z());
  }
  for (const auto& t : mesh.triangles) u32(t[0]), u32(t[1]), u32(t[2]);
  ++parts_;
}

void GeometryFrameWriter::add_polyline(const std::vector<Vec3>& points, bool closed) {
  u32(static_cast<uint32_t>(closed ? PartKind::LineLoop : PartKind::LineStrip));
  u32(static_cast<uint32_t>(points.size()));
  u32(0);
  for (const auto& p : points) f32(p.x()), f32(p.y()), f32(p.z());
  ++parts_;
}

std::string GeometryFrameWriter::finish() {
  std::memcpy(out_.data() + parts_at_, &parts_, 2);
  return std::move(out_);
}

}  // namespace c3d::classroom::detail
