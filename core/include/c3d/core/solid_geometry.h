#pragma once
// A solid: its OpenCASCADE shape, its faces as exact surfaces, and its mass
// properties computed once.
#include <memory>
#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "c3d/core/bbox.h"
#include "c3d/core/surface_geometry.h"

namespace c3d {

class SolidGeometry {
 public:
  /// Takes a closed shape; computes volume, area and faces. Throws
  /// c3d::Undefined if the shape is empty or not a valid solid.
  explicit SolidGeometry(TopoDS_Shape shape);

  const TopoDS_Shape& shape() const { return shape_; }
  /// Each face of the boundary as a surface trimmed to the face's UV bounds.
  const std::vector<SurfacePtr>& faces() const { return faces_; }
  double volume() const { return volume_; }
  double area() const { return area_; }
  BBox bbox() const { return bbox_; }
  /// The face nearest to q and its index.
  std::size_t nearest_face(const Vec3& q) const;
  void append_canonical(std::string& out) const;

 private:
  TopoDS_Shape shape_;
  std::vector<SurfacePtr> faces_;
  double volume_ = 0, area_ = 0;
  BBox bbox_;
};

using SolidPtr = std::shared_ptr<const SolidGeometry>;

}  // namespace c3d
