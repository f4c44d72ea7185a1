// Lines, planes and the elementary constructions of construction.md.
#include <cmath>

#include "c3d/core/build_inputs.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/analytic_intersections.h"
#include "ops/on_object.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

Value build_line(const BuildInputs& in) {
  const auto pts = in.refs("through");
  const Vec3 &a = point_of(*pts[0]), &b = point_of(*pts[1]);
  const Vec3 d = unit_between(a, b, "its two points coincide, so no line is defined");
  return LineValue{a, d, std::make_pair(a, b)};
}

Value build_plane(const BuildInputs& in) {
  const auto pts = in.refs("through");
  const Vec3 &a = point_of(*pts[0]), &b = point_of(*pts[1]), &c = point_of(*pts[2]);
  const Vec3 n = (b - a).cross(c - a);
  const double scale = std::max({1.0, (b - a).squaredNorm(), (c - a).squaredNorm()});
  if (!(n.norm() > kCoincidence * scale))
    throw Undefined("its three points are collinear, so no plane is defined");
  return PlaneValue{a, n.normalized()};
}

Value build_symmetry_plane(const BuildInputs& in) {
  const auto pts = in.refs("of");
  const Vec3 &a = point_of(*pts[0]), &b = point_of(*pts[1]);
  return PlaneValue{0.5 * (a + b),
                    unit_between(a, b, "its two points coincide, so no symmetry plane is defined")};
}

Value build_plane_normal_to_line(const BuildInputs& in) {
  return PlaneValue{point_of(in.ref("point")), in.ref_as<LineValue>("line").direction};
}

Value build_line_normal_to_plane(const BuildInputs& in) {
  return LineValue{point_of(in.ref("point")), in.ref_as<PlaneValue>("plane").normal, {}};
}

Value build_angle_bisector(const BuildInputs& in) {
  const auto ls = in.refs("lines");
  const auto &l1 = std::get<LineValue>(*ls[0]), &l2 = std::get<LineValue>(*ls[1]);
  const Vec3 p = intersect_lines(l1, l2);
  const Vec3 d = unit(l1.direction + l2.direction,
                      "the lines are antiparallel, so they have no angle bisector");
  return LineValue{p, d, {}};
}

Value build_tangent(const BuildInputs& in) {
  const CurvePtr c = as_curve(in.ref("curve"));
  const Vec3 p = point_of(in.ref("point"));
  const double t = parameter_on_curve(*c, p, in.ref_id("point"), in.ref_id("curve"));
  const CurveJet j = c->jet(t);
  return LineValue{p, unit(j.d1, "the curve is singular here (zero velocity), so it has no tangent"),
                   {}};
}

Vec3 unit_normal_at(const BuildInputs& in, Vec3& p) {
  p = point_of(in.ref("point"));
  const SurfacePoint sp = locate_on_surface(in.ref("surface"), p, in.ref_id("point"),
                                            in.ref_id("surface"));
  const SurfaceJet j = sp.surface->jet(sp.uv.x(), sp.uv.y());
  return unit(j.du.cross(j.dv), "the surface is singular here, so it has no normal");
}

Value build_surface_normal(const BuildInputs& in) {
  Vec3 p;
  const Vec3 n = unit_normal_at(in, p);
  return LineValue{p, n, {}};
}

Value build_tangent_plane(const BuildInputs& in) {
  Vec3 p;
  const Vec3 n = unit_normal_at(in, p);
  return PlaneValue{p, n};
}

/// Lines tangent to two coplanar circles: indices 0, 1 the outer tangents,
/// 2, 3 the inner ones (crossing between the circles); within each pair the
/// one whose normal turns counter-clockwise from the centre line first.
Value build_common_tangent(const BuildInputs& in) {
  const auto cs = in.refs("circles");
  const auto &k1 = std::get<CircleValue>(*cs[0]), &k2 = std::get<CircleValue>(*cs[1]);
  const int64_t index = in.integer("index");
  const double scale = std::max({1.0, k1.radius, k2.radius, (k2.center - k1.center).norm()});
  if (k1.normal.cross(k2.normal).norm() > 1e-9 ||
      std::abs((k2.center - k1.center).dot(k1.normal)) > 1e-9 * scale)
    throw Undefined("the circles are not coplanar, so they have no common tangent");
  const Vec3 n = k1.normal;
  const Vec3 D = k2.center - k1.center;
  const double d = D.norm();
  if (!(d > kCoincidence * scale))
    throw Undefined("the circles are concentric, so they have no common tangent");
  const Vec3 u = D / d, w = n.cross(u);
  const bool inner = index >= 2;
  const double k = inner ? -(k1.radius + k2.radius) : (k2.radius - k1.radius);
  const double a = k / d;
  if (std::abs(a) > 1 + 1e-15)
    throw Undefined(inner ? "the circles overlap, so they have no inner common tangent"
                          : "one circle lies inside the other, so they have no common tangent");
  const double b = std::sqrt(std::max(0.0, 1 - a * a)) * ((index % 2 == 0) ? 1 : -1);
  const Vec3 normal = a * u + b * w;  // unit normal of the tangent line within the plane
  const Vec3 touch = k1.center - k1.radius * normal;
  return LineValue{touch, n.cross(normal).normalized(), {}};
}

}  // namespace

void register_line_plane_ops(OperationRegistry& r) {
  r.add({.name = "line", .menu = Menu::TwoD, .result = Kind::Line,
         .fields = {ref_list("through", kPoint, 2, 2, "two points A, B")},
         .build = build_line, .help = "Line through two points, from A to B."});
  r.add({.name = "plane", .menu = Menu::ThreeD, .result = Kind::Plane,
         .fields = {ref_list("through", kPoint, 3, 3, "three points A, B, C")},
         .build = build_plane,
         .help = "Plane through three points, normal along (B-A)x(C-A)."});
  r.add({.name = "symmetry_plane", .menu = Menu::Construct, .result = Kind::Plane,
         .fields = {ref_list("of", kPoint, 2, 2, "two points A, B")},
         .build = build_symmetry_plane,
         .help = "Plane through the midpoint of A and B, normal along B-A."});
  r.add({.name = "plane_normal_to_line", .menu = Menu::Construct, .result = Kind::Plane,
         .fields = {ref("line", kLine), ref("point", kPoint)},
         .build = build_plane_normal_to_line,
         .help = "Plane through the point, normal to the line."});
  r.add({.name = "line_normal_to_plane", .menu = Menu::Construct, .result = Kind::Line,
         .fields = {ref("plane", kPlane), ref("point", kPoint)},
         .build = build_line_normal_to_plane,
         .help = "Line through the point along the plane's normal."});
  r.add({.name = "angle_bisector", .menu = Menu::Construct, .result = Kind::Line,
         .fields = {ref_list("lines", kLine, 2, 2, "two intersecting lines")},
         .build = build_angle_bisector,
         .help = "Bisector of two intersecting lines, along d1/|d1|+d2/|d2|."});
  r.add({.name = "tangent", .menu = Menu::Construct, .result = Kind::Line,
         .fields = {ref("curve", kCurveKinds), ref("point", kPoint, "a point on the curve")},
         .build = build_tangent, .help = "Tangent of a curve at a point on it."});
  r.add({.name = "surface_normal", .menu = Menu::Construct, .result = Kind::Line,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface")},
         .build = build_surface_normal, .help = "Normal line of a surface at a point on it."});
  r.add({.name = "tangent_plane", .menu = Menu::Construct, .result = Kind::Plane,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface")},
         .build = build_tangent_plane, .help = "Tangent plane of a surface at a point on it."});
  r.add({.name = "common_tangent", .menu = Menu::TwoD, .result = Kind::Line,
         .fields = {ref_list("circles", kCircle, 2, 2, "two coplanar circles"),
                    settable(defaulted(integer("index", 0, 3, "0, 1 outer; 2, 3 inner"), int64_t{0}))},
         .build = build_common_tangent,
         .help = "Common tangent of two coplanar circles (index 0, 1 outer, 2, 3 inner)."});
}

}  // namespace c3d::ops
