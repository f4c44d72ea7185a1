#pragma once
// Internal: the paraboloid p(u, v) = o + u e1 + v e2 + (k1 u^2 + k2 v^2)/2 n on
// |u|, |v| <= h, with closed-form derivatives; its OpenCASCADE form is the
// same biquadratic polynomial as a Bezier patch with knots at -h and h, so
// the parameters agree.
#include <mutex>

#include <Geom_Surface.hxx>

#include "c3d/core/surface_geometry.h"

namespace c3d {

class OsculatingParaboloid final : public SurfaceGeometry {
 public:
  OsculatingParaboloid(const Vec3& origin, const Vec3& e1, const Vec3& e2, const Vec3& n, double k1,
                       double k2, double h);
  ParameterBounds bounds() const override { return {-h_, h_, -h_, h_}; }
  SurfaceJet jet(double u, double v) const override;
  opencascade::handle<Geom_Surface> to_occt() const override;
  void append_canonical(std::string& out) const override;

 private:
  Vec3 o_, e1_, e2_, n_;
  double k1_, k2_, h_;
  mutable std::once_flag occt_once_;
  mutable opencascade::handle<Geom_Surface> occt_;
};

}  // namespace c3d
