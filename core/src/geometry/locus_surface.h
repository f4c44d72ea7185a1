#pragma once
// The surface a curve traces while a driver runs (Archimedes Geo3D's traces
// of curves): S(u, v) is the traced curve at driver value v, at the fraction
// u of its parameter range. In u it is exact (the traced curves' own
// derivatives); in v it is the interpolation of the traced curves on
// Chebyshev-Lobatto nodes of the driver's parameter, piece by piece, so its
// mixed and v-derivatives are those of the interpolant (measured:
// docs/accuracy.md).
#include <vector>

#include "c3d/core/curve_geometry.h"
#include "geometry/sweep_surfaces.h"
#include "ops/adaptive_sampling.h"

namespace c3d {

class LocusSurface final : public ApproximatedSurface {
 public:
  LocusSurface(std::vector<ops::SampledPiece<CurvePtr>> pieces, bool v_periodic);
  ParameterBounds bounds() const override;
  bool is_u_periodic() const override { return u_periodic_; }
  bool is_v_periodic() const override { return v_periodic_; }
  SurfaceJet jet(double u, double v) const override;

 private:
  int approximation_columns() const override;
  std::vector<ops::SampledPiece<CurvePtr>> pieces_;
  bool u_periodic_, v_periodic_;
};

/// The point of `c` at the fraction u of its parameter range.
Vec3 point_at_fraction(const CurveGeometry& c, double u);

}  // namespace c3d
