#pragma once
// A parametric surface with exact partial derivatives up to the third order.
// Planes, spheres, faces of solids, NURBS, sweeps and surfaces of revolution
// implement it, so that surface curvatures and intersection curves see one
// interface.
#include <memory>
#include <mutex>
#include <string>

#include <Standard_Handle.hxx>

#include "c3d/core/bbox.h"
#include "c3d/core/vec.h"

class Geom_Surface;
class TopoDS_Shape;

namespace c3d {

/// Position and partial derivatives at (u, v).
struct SurfaceJet {
  Vec3 p;
  Vec3 du, dv;
  Vec3 duu, duv, dvv;
  Vec3 duuu, duuv, duvv, dvvv;
};

struct ParameterBounds {
  double u0, u1, v0, v1;
};

class SurfaceGeometry {
 public:
  virtual ~SurfaceGeometry() = default;

  virtual ParameterBounds bounds() const = 0;
  virtual bool is_u_periodic() const { return false; }
  virtual bool is_v_periodic() const { return false; }
  /// Unbounded in both parameters (a plane).
  virtual bool is_unbounded() const { return false; }

  virtual SurfaceJet jet(double u, double v) const = 0;
  virtual Vec3 point(double u, double v) const { return jet(u, v).p; }

  /// Parameters of the surface point nearest to q (sampling, then Newton).
  virtual Vec2 nearest_uv(const Vec3& q) const;
  Vec2 normalize_uv(Vec2 uv) const;

  /// Area by Gauss-Legendre quadrature of |x_u x x_v| on exact derivatives.
  virtual double area() const;
  virtual BBox bbox() const;
  /// area() and bbox(), computed once (the geometry is immutable). An
  /// unbounded surface's cached_area() throws Undefined like area().
  double cached_area() const;
  const BBox& cached_bbox() const;

  /// An OpenCASCADE surface (exact where OCCT has it, else an approximation)
  /// and a face trimmed to the bounds, for display, intersection seeding,
  /// booleans and export.
  virtual opencascade::handle<Geom_Surface> to_occt() const = 0;
  virtual TopoDS_Shape to_face() const;

  virtual void append_canonical(std::string& out) const;

 private:
  mutable std::once_flag area_once_, bbox_once_;
  mutable double area_ = 0;
  mutable bool area_undefined_ = false;
  mutable std::string area_reason_;
  mutable BBox bbox_;

 protected:
  virtual int search_samples() const { return 24; }
};

using SurfacePtr = std::shared_ptr<const SurfaceGeometry>;

}  // namespace c3d
