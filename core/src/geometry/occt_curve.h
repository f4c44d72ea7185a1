#pragma once
// A curve held as an OpenCASCADE Geom_Curve whose D3 is exact (B-splines,
// conics, lines): B-spline and interpolated curves, projections.
#include <Geom_Curve.hxx>

#include "c3d/core/curve_geometry.h"

namespace c3d {

class OcctCurve final : public CurveGeometry {
 public:
  explicit OcctCurve(opencascade::handle<Geom_Curve> curve);
  double first_parameter() const override { return first_; }
  double last_parameter() const override { return last_; }
  bool is_periodic() const override { return periodic_; }
  CurveJet jet(double t) const override;
  Vec3 point(double t) const override;
  opencascade::handle<Geom_Curve> to_occt() const override { return curve_; }
  void append_canonical(std::string& out) const override;
  BBox bbox() const override;
  std::vector<double> breakpoints() const override;

 private:
  int search_samples() const override { return samples_; }
  opencascade::handle<Geom_Curve> curve_;
  double first_, last_;
  bool periodic_;
  int samples_;
};

}  // namespace c3d
