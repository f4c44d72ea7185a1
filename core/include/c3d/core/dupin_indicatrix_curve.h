#pragma once
// The Dupin indicatrix as one curve object of the language: an ellipse at an
// elliptic point, four hyperbola branches at a hyperbolic one, two lines at a
// parabolic one (surface_curvature_tools.h). Positions and derivatives are
// closed forms of the conics (no approximation).
//
// Parameter: branch i (0-based) runs over t in [i, i + 1]; a single ellipse
// over [0, 1] (closed, periodic). Branches are disjoint, so a renderer or a
// topological algorithm takes them one at a time (branch_count,
// branch_occt). Infinite branches are cut where they reach
// kIndicatrixReach times their distance from the point: hyperbola parameters
// |sigma| <= acosh(kIndicatrixReach), line half-lengths kIndicatrixReach
// times the lines' distance from the point.
#include <vector>

#include <Standard_Handle.hxx>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/surface_curvature_tools.h"

class Geom_Curve;

namespace c3d {

inline constexpr double kIndicatrixReach = 3.0;

class DupinIndicatrixCurve final : public CurveGeometry {
 public:
  explicit DupinIndicatrixCurve(const DupinIndicatrix& d);

  double first_parameter() const override { return 0; }
  double last_parameter() const override { return static_cast<double>(branches_.size()); }
  bool is_periodic() const override { return branches_.size() == 1; }
  bool is_closed() const override { return branches_.size() == 1; }
  CurveJet jet(double t) const override;
  /// Nearest point searched on every branch (Newton kept inside its branch).
  double nearest_parameter(const Vec3& q) const override;
  std::vector<double> breakpoints() const override;
  BBox bbox() const override;
  /// The first branch (exact: Geom_Ellipse, Geom_Hyperbola or Geom_Line,
  /// trimmed); branch_occt gives every branch.
  opencascade::handle<Geom_Curve> to_occt() const override { return branch_occt(0); }
  void append_canonical(std::string& out) const override;

  int branch_count() const { return static_cast<int>(branches_.size()); }
  /// Branch i as an exact OpenCASCADE curve trimmed to the branch, on its own
  /// parameter (not t).
  opencascade::handle<Geom_Curve> branch_occt(int i) const;
  const std::string& classification() const { return classification_; }

 private:
  /// x(s) = origin + (a(s) ex + b(s) ey) with s in [s0, s1] mapped from
  /// t in [i, i + 1]. Ellipse: a = A cos s, b = B sin s; hyperbola:
  /// a = A cosh s, b = B sinh s; line: a = A, b = s.
  enum class Shape { Ellipse, Hyperbola, Line };
  struct Branch {
    Shape shape;
    Vec3 ex, ey;  // orthonormal units of the tangent plane
    double A, B, s0, s1;
  };
  CurveJet branch_jet(const Branch& b, double s) const;
  Vec3 origin_, normal_;
  std::vector<Branch> branches_;
  std::string classification_;
};

}  // namespace c3d
