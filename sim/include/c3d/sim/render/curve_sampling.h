#pragma once
// Points along curves for tubes and combs, refined where the curve
// turns, from the curves' exact evaluation (deterministic: fixed start grid,
// fixed refinement rule).
#include <vector>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/value.h"

namespace c3d::sim::render {

struct CurveSamples {
  std::vector<double> parameters;
  std::vector<Vec3> points;
  bool closed = false;  // the last point joins the first (not repeated)
};

/// Samples over [first, last]: 96 uniform, intervals bisected while the
/// tangent turns more than 4 degrees across them or the midpoint leaves the
/// chord by more than `tolerance` metres, at most 4096 points. Closed or
/// periodic curves are marked closed. Throws what the curve's evaluation
/// throws (c3d::Undefined, OCCT failures are the caller's).
CurveSamples sample_curve(const CurveGeometry& curve, double tolerance, double first, double last);
CurveSamples sample_curve(const CurveGeometry& curve, double tolerance);

}  // namespace c3d::sim::render
