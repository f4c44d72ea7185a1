#pragma once
// Surfaces with closed-form derivatives: plane and sphere.
#include <Geom_Surface.hxx>

#include "c3d/core/surface_geometry.h"
#include "c3d/core/value.h"

namespace c3d {

/// p(u, v) = point + u X + v Y, (X, Y, normal) right-handed, X as OCCT's gp_Ax3
/// chooses it, so that uv agree with Geom_Plane.
class PlaneSurface final : public SurfaceGeometry {
 public:
  explicit PlaneSurface(const PlaneValue& p);
  ParameterBounds bounds() const override { return {-1, 1, -1, 1}; }
  bool is_unbounded() const override { return true; }
  SurfaceJet jet(double u, double v) const override;
  Vec2 nearest_uv(const Vec3& q) const override;
  double area() const override;
  BBox bbox() const override;
  opencascade::handle<Geom_Surface> to_occt() const override;
  void append_canonical(std::string& out) const override;

  const Vec3& x_axis() const { return x_; }
  const Vec3& y_axis() const { return y_; }

 private:
  PlaneValue p_;
  Vec3 x_, y_;
};

/// OCCT's spherical parametrization about the world z axis: u longitude from
/// +x in [0, 2 pi), v latitude in [-pi/2, pi/2].
class SphereSurface final : public SurfaceGeometry {
 public:
  explicit SphereSurface(const SphereValue& s) : s_(s) {}
  ParameterBounds bounds() const override;
  bool is_u_periodic() const override { return true; }
  SurfaceJet jet(double u, double v) const override;
  Vec2 nearest_uv(const Vec3& q) const override;
  double area() const override;
  BBox bbox() const override;
  opencascade::handle<Geom_Surface> to_occt() const override;
  void append_canonical(std::string& out) const override;

 private:
  SphereValue s_;
};

}  // namespace c3d
