#include "geometry/analytic_curves.h"

#include <cmath>

#include <GeomAPI_PointsToBSpline.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Ax2.hxx>

#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/occt_convert.h"

namespace c3d {

namespace {
constexpr double kTwoPi = 2.0 * M_PI;
}

// ---- line ----
LineCurve::LineCurve(const LineValue& l) : p_(l.point), d_(l.direction) {
  if (l.segment) {
    first_ = (l.segment->first - p_).dot(d_);
    last_ = (l.segment->second - p_).dot(d_);
  } else {
    first_ = -1.0;  // display extent of a line known only by point and direction
    last_ = 1.0;
  }
}
CurveJet LineCurve::jet(double t) const { return {p_ + t * d_, d_, Vec3::Zero(), Vec3::Zero()}; }
double LineCurve::nearest_parameter(const Vec3& q) const { return (q - p_).dot(d_); }
BBox LineCurve::bbox() const {
  BBox b;
  b.add(point(first_));
  b.add(point(last_));
  return b;
}
opencascade::handle<Geom_Curve> LineCurve::to_occt() const {
  return new Geom_TrimmedCurve(new Geom_Line(to_gp_pnt(p_), to_gp_dir(d_)), first_, last_);
}
void LineCurve::append_canonical(std::string& out) const {
  out += "line ";
  canonical::append(out, p_);
  canonical::append(out, d_);
  canonical::append(out, first_);
  canonical::append(out, last_);
}

// ---- circle ----
CircleCurve::CircleCurve(const CircleValue& c) : c_(c), y_(c.normal.cross(c.x_axis)) {}
double CircleCurve::last_parameter() const { return kTwoPi; }
CurveJet CircleCurve::jet(double t) const {
  const double co = std::cos(t), si = std::sin(t), r = c_.radius;
  const Vec3 radial = co * c_.x_axis + si * y_, along = -si * c_.x_axis + co * y_;
  return {c_.center + r * radial, r * along, -r * radial, -r * along};
}
double CircleCurve::nearest_parameter(const Vec3& q) const {
  const Vec3 d = q - c_.center;
  const double x = d.dot(c_.x_axis), y = d.dot(y_);
  if (std::hypot(x, y) == 0) return 0;  // every point is nearest: take the start
  return normalize_parameter(std::atan2(y, x));
}
double CircleCurve::length() const { return kTwoPi * c_.radius; }
BBox CircleCurve::bbox() const {
  // Exact: along axis i the circle reaches r*sqrt(1 - n_i^2) from its centre.
  Vec3 h;
  for (int i = 0; i < 3; ++i)
    h[i] = c_.radius * std::sqrt(std::max(0.0, 1 - c_.normal[i] * c_.normal[i]));
  BBox b;
  b.add(c_.center - h);
  b.add(c_.center + h);
  return b;
}
opencascade::handle<Geom_Curve> CircleCurve::to_occt() const {
  return new Geom_Circle(
      gp_Ax2(to_gp_pnt(c_.center), to_gp_dir(c_.normal), to_gp_dir(c_.x_axis)), c_.radius);
}
void CircleCurve::append_canonical(std::string& out) const {
  out += "circle ";
  canonical::append(out, c_.center);
  canonical::append(out, c_.normal);
  canonical::append(out, c_.x_axis);
  canonical::append(out, c_.radius);
}

// ---- ellipse ----
EllipseCurve::EllipseCurve(const EllipseValue& e) : e_(e), y_(e.normal.cross(e.major_direction)) {}
double EllipseCurve::last_parameter() const { return kTwoPi; }
CurveJet EllipseCurve::jet(double t) const {
  const double co = std::cos(t), si = std::sin(t);
  const Vec3 a = e_.major_radius * e_.major_direction, b = e_.minor_radius * y_;
  return {e_.center + co * a + si * b, -si * a + co * b, -co * a - si * b, si * a - co * b};
}
BBox EllipseCurve::bbox() const {
  Vec3 h;
  for (int i = 0; i < 3; ++i)
    h[i] = std::hypot(e_.major_radius * e_.major_direction[i], e_.minor_radius * y_[i]);
  BBox b;
  b.add(e_.center - h);
  b.add(e_.center + h);
  return b;
}
opencascade::handle<Geom_Curve> EllipseCurve::to_occt() const {
  return new Geom_Ellipse(
      gp_Ax2(to_gp_pnt(e_.center), to_gp_dir(e_.normal), to_gp_dir(e_.major_direction)),
      e_.major_radius, e_.minor_radius);
}
void EllipseCurve::append_canonical(std::string& out) const {
  out += "ellipse ";
  canonical::append(out, e_.center);
  canonical::append(out, e_.normal);
  canonical::append(out, e_.major_direction);
  canonical::append(out, e_.major_radius);
  canonical::append(out, e_.minor_radius);
}

// ---- helix ----
HelixCurve::HelixCurve(const Vec3& axis_point, const Vec3& axis_direction, const Vec3& start,
                       double parameter, double angle_radians)
    : a_(axis_direction.normalized()), c_(parameter), angle_(angle_radians) {
  foot_ = axis_point + (start - axis_point).dot(a_) * a_;
  const Vec3 radial = start - foot_;
  r_ = radial.norm();
  if (!(r_ > 1e-12 * (1 + start.norm())))
    throw Undefined("the helix's start point lies on its axis, so the helix has no radius");
  x_ = radial / r_;
  y_ = a_.cross(x_);
}
CurveJet HelixCurve::jet(double t) const {
  const double co = std::cos(t), si = std::sin(t);
  const Vec3 radial = co * x_ + si * y_, along = -si * x_ + co * y_;
  return {foot_ + r_ * radial + c_ * t * a_, r_ * along + c_ * a_, -r_ * radial, -r_ * along};
}
double HelixCurve::length() const { return std::abs(angle_) * std::hypot(r_, c_); }
int HelixCurve::search_samples() const {
  return 16 + static_cast<int>(std::ceil(std::abs(angle_) / kTwoPi * 32));
}
opencascade::handle<Geom_Curve> HelixCurve::to_occt() const {
  // For display and sweeping only: differential geometry uses jet().
  std::call_once(occt_once_, [this] {
    const int n = 8 + static_cast<int>(std::ceil(std::abs(angle_) / kTwoPi * 48));
    TColgp_Array1OfPnt pts(1, n + 1);
    for (int i = 0; i <= n; ++i) pts.SetValue(i + 1, to_gp_pnt(point(angle_ * i / n)));
    GeomAPI_PointsToBSpline approx(pts, 3, 8, GeomAbs_C2, 1e-7);
    occt_ = approx.Curve();
  });
  return occt_;
}
void HelixCurve::append_canonical(std::string& out) const {
  out += "helix ";
  canonical::append(out, foot_);
  canonical::append(out, a_);
  canonical::append(out, x_);
  canonical::append(out, r_);
  canonical::append(out, c_);
  canonical::append(out, angle_);
}

}  // namespace c3d
