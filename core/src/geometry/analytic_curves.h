#pragma once
// Curves with closed-form derivatives: line, circle, ellipse, helix.
#include <mutex>

#include <Geom_Curve.hxx>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/value.h"

namespace c3d {

/// Infinite line, t = metres from `point` along `direction`. A line through two
/// points has the range [0, |B-A|] for display and length; glued points may
/// still go anywhere on it.
class LineCurve final : public CurveGeometry {
 public:
  explicit LineCurve(const LineValue& l);
  double first_parameter() const override { return first_; }
  double last_parameter() const override { return last_; }
  bool is_unbounded() const override { return true; }
  bool is_closed() const override { return false; }
  CurveJet jet(double t) const override;
  double nearest_parameter(const Vec3& q) const override;
  double length() const override { return last_ - first_; }
  BBox bbox() const override;
  opencascade::handle<Geom_Curve> to_occt() const override;
  void append_canonical(std::string& out) const override;

 private:
  Vec3 p_, d_;
  double first_, last_;
};

class CircleCurve final : public CurveGeometry {
 public:
  explicit CircleCurve(const CircleValue& c);
  double first_parameter() const override { return 0; }
  double last_parameter() const override;
  bool is_periodic() const override { return true; }
  bool is_closed() const override { return true; }
  CurveJet jet(double t) const override;
  double nearest_parameter(const Vec3& q) const override;
  double length() const override;
  BBox bbox() const override;
  opencascade::handle<Geom_Curve> to_occt() const override;
  void append_canonical(std::string& out) const override;

 private:
  CircleValue c_;
  Vec3 y_;
};

class EllipseCurve final : public CurveGeometry {
 public:
  explicit EllipseCurve(const EllipseValue& e);
  double first_parameter() const override { return 0; }
  double last_parameter() const override;
  bool is_periodic() const override { return true; }
  bool is_closed() const override { return true; }
  CurveJet jet(double t) const override;
  BBox bbox() const override;
  opencascade::handle<Geom_Curve> to_occt() const override;
  void append_canonical(std::string& out) const override;

 private:
  EllipseValue e_;
  Vec3 y_;
};

/// Exact helix: the start point rotated by sigma about the axis
/// (counter-clockwise seen against the axis direction) and moved c*sigma along
/// it; t = sigma in radians over [0, angle].
class HelixCurve final : public CurveGeometry {
 public:
  /// Throws Undefined if the start point is on the axis.
  HelixCurve(const Vec3& axis_point, const Vec3& axis_direction, const Vec3& start,
             double parameter, double angle_radians);
  double first_parameter() const override { return 0; }
  double last_parameter() const override { return angle_; }
  bool is_closed() const override { return false; }
  CurveJet jet(double t) const override;
  double length() const override;
  opencascade::handle<Geom_Curve> to_occt() const override;
  void append_canonical(std::string& out) const override;

  double radius() const { return r_; }
  double parameter() const { return c_; }
  const Vec3& axis_direction() const { return a_; }
  const Vec3& axis_foot() const { return foot_; }

 private:
  int search_samples() const override;
  Vec3 foot_, a_, x_, y_;
  double r_, c_, angle_;
  mutable std::once_flag occt_once_;
  mutable opencascade::handle<Geom_Curve> occt_;
};

}  // namespace c3d
