#pragma once
// A part of a locus: the curve a point traces while a driver runs, sampled by
// re-evaluating the construction (ops/locus_ops.cpp) and represented by
// polynomial interpolation on Chebyshev-Lobatto nodes, piece by piece. Its
// parameter is the driver's (a glued point's curve parameter, or an angle
// in degrees). Positions at the nodes are exact; between them the
// interpolant is within the sampling tolerance (1e-7 of the model), and its
// derivatives converge spectrally, so the differential geometry on a locus
// is accurate far beyond finite differences (measured: docs/accuracy.md).
#include <mutex>
#include <vector>

#include <Geom_Curve.hxx>

#include "c3d/core/curve_geometry.h"
#include "ops/adaptive_sampling.h"

namespace c3d {

class LocusCurve final : public CurveGeometry {
 public:
  /// Adjacent pieces (each one's b the next one's a); periodic when the
  /// driver runs around a closed curve and the locus closes with it.
  LocusCurve(std::vector<ops::SampledPiece<Vec3>> pieces, bool periodic);
  double first_parameter() const override { return pieces_.front().a; }
  double last_parameter() const override { return pieces_.back().b; }
  bool is_periodic() const override { return periodic_; }
  CurveJet jet(double t) const override;
  Vec3 point(double t) const override;
  std::vector<double> breakpoints() const override;
  opencascade::handle<Geom_Curve> to_occt() const override;
  std::size_t piece_count() const { return pieces_.size(); }

 private:
  int search_samples() const override;
  const ops::SampledPiece<Vec3>& piece_at(double& t) const;
  std::vector<ops::SampledPiece<Vec3>> pieces_;
  bool periodic_;
  mutable std::once_flag occt_once_;
  mutable opencascade::handle<Geom_Curve> occt_;
};

}  // namespace c3d
