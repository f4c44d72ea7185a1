#pragma once
// A surface held as an OpenCASCADE Geom_Surface with exact D3 (B-spline,
// cylinder, cone, ... surfaces), trimmed to parameter bounds (a face's).
#include <Geom_Surface.hxx>

#include "c3d/core/surface_geometry.h"

namespace c3d {

class OcctSurface final : public SurfaceGeometry {
 public:
  OcctSurface(opencascade::handle<Geom_Surface> surface, ParameterBounds bounds);
  /// The surface's own natural bounds.
  explicit OcctSurface(opencascade::handle<Geom_Surface> surface);
  ParameterBounds bounds() const override { return bounds_; }
  bool is_u_periodic() const override { return u_periodic_; }
  bool is_v_periodic() const override { return v_periodic_; }
  SurfaceJet jet(double u, double v) const override;
  Vec3 point(double u, double v) const override;
  opencascade::handle<Geom_Surface> to_occt() const override { return surface_; }
  void append_canonical(std::string& out) const override;

 private:
  opencascade::handle<Geom_Surface> surface_;
  ParameterBounds bounds_;
  bool u_periodic_, v_periodic_;
};

}  // namespace c3d
