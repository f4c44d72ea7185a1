#pragma once
// A parametric space curve with exact derivatives up to the third. Every curve
// kind of the construction language (line, circle, ellipse, B-spline, helix,
// intersection curve, sweep edge) implements it, so that the differential
// geometry tools see one interface.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Standard_Handle.hxx>

#include "c3d/core/bbox.h"
#include "c3d/core/vec.h"

class Geom_Curve;

namespace c3d {

/// Position and first three derivatives of a curve with respect to its own
/// parameter t (metres, metres per unit t, ...).
struct CurveJet {
  Vec3 p, d1, d2, d3;
};

class CurveGeometry {
 public:
  virtual ~CurveGeometry() = default;

  virtual double first_parameter() const = 0;
  virtual double last_parameter() const = 0;
  /// A periodic curve wraps its parameter (circles, ellipses, closed splines).
  virtual bool is_periodic() const { return false; }
  /// Start and end coincide.
  virtual bool is_closed() const;
  /// An unbounded curve (a line): parameters beyond the range are valid.
  virtual bool is_unbounded() const { return false; }

  /// Exact position and derivatives at t (closed forms or the representation's
  /// own derivatives, never difference quotients).
  virtual CurveJet jet(double t) const = 0;
  virtual Vec3 point(double t) const { return jet(t).p; }

  /// Parameter of the point of the curve nearest to q (global search by
  /// sampling, then Newton on the exact derivatives).
  virtual double nearest_parameter(const Vec3& q) const;
  /// The point of the curve nearest to q. Curves defined implicitly (surface
  /// intersections) refine it exactly onto their defining surfaces.
  virtual Vec3 nearest_point(const Vec3& q) const { return point(nearest_parameter(q)); }
  /// The jet at the curve point nearest to p, and that point's distance from p.
  /// The derivatives may be taken with respect to a local parameter: only
  /// parametrization-invariant quantities (frame, curvature, torsion) may be
  /// read from them.
  virtual CurveJet jet_near(const Vec3& p, double& distance) const;
  /// Parameter mapped into the range (wrapped if periodic, clamped otherwise).
  double normalize_parameter(double t) const;

  /// Parameters inside the range where a derivative may jump (B-spline knots);
  /// quadratures split there.
  virtual std::vector<double> breakpoints() const { return {}; }
  /// How many samples over the whole range a search needs so that no two
  /// nearest points or roots fall between neighbours (nearest_parameter,
  /// a plane's intersection).
  virtual int search_samples() const { return 64; }

  /// Arc length over the whole range (closed form or Gauss-Legendre on |x'|).
  virtual double length() const;
  virtual BBox bbox() const;
  /// bbox() and length(), computed once (the geometry is immutable).
  const BBox& cached_bbox() const;
  double cached_length() const;

  /// An OpenCASCADE curve for display, export and topological algorithms.
  /// Exact where OCCT can represent the curve, else an approximation.
  virtual opencascade::handle<Geom_Curve> to_occt() const = 0;

  /// Appends an exact, canonical description (for the state hash).
  virtual void append_canonical(std::string& out) const;

 private:
  mutable std::once_flag bbox_once_, length_once_;
  mutable BBox bbox_;
  mutable double length_ = 0;
  mutable std::string length_error_;
};

using CurvePtr = std::shared_ptr<const CurveGeometry>;

/// Gauss-Legendre arc length of c over [a, b], adaptively subdivided.
double integrate_arc_length(const CurveGeometry& c, double a, double b);

}  // namespace c3d
