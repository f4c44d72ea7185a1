#include "c3d/core/value_mesh.h"

#include <algorithm>

#include <TopoDS_Shape.hxx>

#include "c3d/core/errors.h"

namespace c3d {

namespace {

double deflection_for(const BBox& box, double relative, double floor) {
  return std::max(floor, relative * box.diagonal());
}

}  // namespace

bool has_mesh(const Value& value) {
  if (const auto* s = std::get_if<SurfaceValue>(&value)) return s->surface && !s->surface->is_unbounded();
  if (const auto* s = std::get_if<SolidValue>(&value)) return s->solid != nullptr;
  return false;
}

TriangleMesh mesh_of_value(const Value& value, double relative_deflection, double min_deflection) {
  if (!has_mesh(value)) throw Undefined("it has no bounded surface to mesh");
  if (const auto* s = std::get_if<SurfaceValue>(&value))
    return triangulate(s->surface->to_face(),
                       deflection_for(s->surface->cached_bbox(), relative_deflection, min_deflection));
  const auto& solid = *std::get<SolidValue>(value).solid;
  return triangulate(solid.shape(), deflection_for(solid.bbox(), relative_deflection, min_deflection));
}

}  // namespace c3d
