// Measurement: distance, angle, length, area, volume.
#include <cmath>

#include <BRepExtrema_DistShapeShape.hxx>

#include "c3d/core/build_inputs.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/register_ops.h"
#include "ops/value_shape.h"

namespace c3d::ops {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

double point_line(const Vec3& p, const LineValue& l) {
  const Vec3 d = p - l.point;
  return (d - d.dot(l.direction) * l.direction).norm();
}

/// Closed forms where the pair has one; nullopt otherwise.
std::optional<double> closed_form_distance(const Value& a, const Value& b) {
  if (auto* p = std::get_if<PointValue>(&a)) {
    const Vec3& x = p->point;
    if (auto* q = std::get_if<PointValue>(&b)) return (x - q->point).norm();
    if (auto* l = std::get_if<LineValue>(&b)) return point_line(x, *l);
    if (auto* pl = std::get_if<PlaneValue>(&b)) return std::abs((x - pl->point).dot(pl->normal));
    if (auto* s = std::get_if<SphereValue>(&b)) return std::abs((x - s->center).norm() - s->radius);
    if (auto* c = std::get_if<CircleValue>(&b)) {
      const Vec3 d = x - c->center;
      const double h = d.dot(c->normal);
      const double rho = (d - h * c->normal).norm();
      return std::hypot(rho - c->radius, h);
    }
    if (CurvePtr c = as_curve(b)) return (c->point(c->nearest_parameter(x)) - x).norm();
    if (SurfacePtr s = as_surface(b)) {
      const Vec2 uv = s->nearest_uv(x);
      return (s->point(uv.x(), uv.y()) - x).norm();
    }
    return std::nullopt;
  }
  if (auto* l1 = std::get_if<LineValue>(&a)) {
    if (auto* l2 = std::get_if<LineValue>(&b)) {
      const Vec3 n = l1->direction.cross(l2->direction);
      if (n.norm() < 1e-12) return point_line(l2->point, *l1);
      return std::abs((l2->point - l1->point).dot(n.normalized()));
    }
    if (auto* pl = std::get_if<PlaneValue>(&b)) {
      if (std::abs(l1->direction.dot(pl->normal)) > 1e-12) return 0.0;
      return std::abs((l1->point - pl->point).dot(pl->normal));
    }
    return std::nullopt;
  }
  if (auto* p1 = std::get_if<PlaneValue>(&a)) {
    if (auto* p2 = std::get_if<PlaneValue>(&b)) {
      if (p1->normal.cross(p2->normal).norm() > 1e-12) return 0.0;
      return std::abs((p2->point - p1->point).dot(p1->normal));
    }
    return std::nullopt;
  }
  if (auto* s1 = std::get_if<SphereValue>(&a))
    if (auto* s2 = std::get_if<SphereValue>(&b)) {
      const double d = (s1->center - s2->center).norm();
      return std::max({0.0, d - s1->radius - s2->radius, std::abs(s1->radius - s2->radius) - d});
    }
  return std::nullopt;
}

Value build_distance(const BuildInputs& in) {
  const auto objs = in.refs("of");
  if (auto d = closed_form_distance(*objs[0], *objs[1])) return ScalarValue{*d};
  if (auto d = closed_form_distance(*objs[1], *objs[0])) return ScalarValue{*d};
  BRepExtrema_DistShapeShape dist(shape_of(*objs[0]), shape_of(*objs[1]));
  if (!dist.IsDone()) throw Undefined("OpenCASCADE could not compute the distance");
  return ScalarValue{dist.Value()};
}

Vec3 direction_of(const Value& v, bool& is_plane) {
  if (auto* l = std::get_if<LineValue>(&v)) return is_plane = false, l->direction;
  return is_plane = true, std::get<PlaneValue>(v).normal;
}

/// Unoriented angle in [0, 90] degrees between lines, planes, or a line and a plane.
Value build_angle(const BuildInputs& in) {
  const auto objs = in.refs("of");
  bool plane_a, plane_b;
  const Vec3 da = direction_of(*objs[0], plane_a), db = direction_of(*objs[1], plane_b);
  const double c = std::min(1.0, std::abs(da.dot(db)));
  const double s = da.cross(db).norm();
  double angle = std::atan2(s, c) * kDegrees;  // accurate near 0 and 90 alike
  if (plane_a != plane_b) angle = 90.0 - angle;
  return ScalarValue{angle};
}

Value build_length(const BuildInputs& in) {
  const Value& v = in.ref("of");
  if (auto* l = std::get_if<LineValue>(&v)) {
    if (!l->segment) throw Undefined("the line is infinite, so it has no length");
    return ScalarValue{(l->segment->second - l->segment->first).norm()};
  }
  return ScalarValue{as_curve(v)->cached_length()};
}

Value build_area(const BuildInputs& in) {
  const Value& v = in.ref("of");
  if (auto* s = std::get_if<SolidValue>(&v)) return ScalarValue{s->solid->area()};
  return ScalarValue{as_surface(v)->cached_area()};
}

Value build_volume(const BuildInputs& in) {
  const Value& v = in.ref("of");
  if (auto* s = std::get_if<SphereValue>(&v))
    return ScalarValue{4.0 / 3.0 * M_PI * s->radius * s->radius * s->radius};
  return ScalarValue{std::get<SolidValue>(v).solid->volume()};
}

const KindSet kMeasurable = KindSet{Kind::Point} | kCurveKinds | kSurfaceKinds;

}  // namespace

void register_measurement_ops(OperationRegistry& r) {
  r.add({.name = "distance", .menu = Menu::Measure, .result = Kind::Scalar,
         .fields = {ref_list("of", kMeasurable, 2, 2, "two objects")},
         .build = build_distance, .help = "Shortest distance between two objects (metres)."});
  r.add({.name = "angle", .menu = Menu::Measure, .result = Kind::Scalar,
         .fields = {ref_list("of", KindSet{Kind::Line, Kind::Plane}, 2, 2, "two lines or planes")},
         .build = build_angle,
         .help = "Angle between two lines or planes, or a line and a plane (degrees, 0..90)."});
  r.add({.name = "length", .menu = Menu::Measure, .result = Kind::Scalar,
         .fields = {ref("of", kCurveKinds)}, .build = build_length,
         .help = "Length of a curve (metres)."});
  r.add({.name = "area", .menu = Menu::Measure, .result = Kind::Scalar,
         .fields = {ref("of", kSurfaceKinds)}, .build = build_area,
         .help = "Area of a surface or a solid's boundary (square metres)."});
  r.add({.name = "volume", .menu = Menu::Measure, .result = Kind::Scalar,
         .fields = {ref("of", KindSet{Kind::Solid, Kind::Sphere})}, .build = build_volume,
         .help = "Volume of a solid (cubic metres)."});
}

}  // namespace c3d::ops
