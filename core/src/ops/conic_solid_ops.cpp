// Circles, ellipses, spheres and the elementary solids.
#include <cmath>

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax2.hxx>

#include "c3d/core/build_inputs.h"
#include "geometry/occt_convert.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

Value build_circle(const BuildInputs& in) {
  if (in.has("through")) {
    const auto pts = in.refs("through");
    const Vec3 &a = point_of(*pts[0]), &b = point_of(*pts[1]), &c = point_of(*pts[2]);
    const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
    const double scale = std::max({1.0, ab.squaredNorm(), ac.squaredNorm()});
    if (!(n.norm() > kCoincidence * scale))
      throw Undefined("its three points are collinear, so no circle passes through them");
    // Circumcentre: a + (|ac|^2 (n x ab) + |ab|^2 (ac x n)) / (2 |n|^2).
    const Vec3 center = a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) /
                                (2 * n.squaredNorm());
    const double r = (a - center).norm();
    return CircleValue{center, n.normalized(), (a - center) / r, r};
  }
  const Vec3 c = point_of(in.ref("center")), p = point_of(in.ref("point")),
             q = point_of(in.ref("plane_point"));
  const Vec3 radial = p - c;
  const double r = radial.norm();
  if (!(r > kCoincidence * scale_of(c, p)))
    throw Undefined("its centre and point coincide, so the radius is zero");
  const Vec3 n = radial.cross(q - c);
  if (!(n.norm() > kCoincidence * std::max(1.0, r * (q - c).norm())))
    throw Undefined("its three points are collinear, so they do not fix the circle's plane");
  return CircleValue{c, n.normalized(), radial / r, r};
}

Value build_ellipse(const BuildInputs& in) {
  const Vec3 c = point_of(in.ref("center")), major = point_of(in.ref("major")),
             minor = point_of(in.ref("minor"));
  const Vec3 x = unit_between(c, major, "its centre and major vertex coincide");
  const double a = (major - c).norm();
  const Vec3 m = minor - c;
  const Vec3 across = m - m.dot(x) * x;
  const double b = across.norm();
  if (!(b > kCoincidence * std::max(1.0, a)))
    throw Undefined("its minor point lies on the major axis, so the minor radius is zero");
  if (b > a * (1 + 1e-15))
    throw Undefined("its minor radius is larger than its major radius");
  return EllipseValue{c, x.cross(across / b), x, a, b};
}

double radius_from(const BuildInputs& in, const Vec3& axis_point, const Vec3* axis_dir) {
  if (in.has("radius")) return in.number("radius");
  const Vec3 p = point_of(in.ref("point"));
  Vec3 d = p - axis_point;
  if (axis_dir) d -= d.dot(*axis_dir) * *axis_dir;
  const double r = d.norm();
  if (!(r > kCoincidence * scale_of(p, axis_point)))
    throw Undefined(axis_dir ? "its point lies on the axis, so the radius is zero"
                             : "its centre and point coincide, so the radius is zero");
  return r;
}

Value build_sphere(const BuildInputs& in) {
  const Vec3 c = point_of(in.ref("center"));
  return SphereValue{c, radius_from(in, c, nullptr)};
}

Value build_cylinder(const BuildInputs& in) {
  const auto axis = in.refs("axis");
  const Vec3 a = point_of(*axis[0]), b = point_of(*axis[1]);
  const Vec3 d = unit_between(a, b, "its two axis points coincide, so it has no height");
  const double r = radius_from(in, a, &d);
  return SolidValue{std::make_shared<SolidGeometry>(
      BRepPrimAPI_MakeCylinder(gp_Ax2(to_gp_pnt(a), to_gp_dir(d)), r, (b - a).norm()).Shape())};
}

Value build_cone(const BuildInputs& in) {
  const Vec3 apex = point_of(in.ref("apex")), base = point_of(in.ref("base_center"));
  const Vec3 d = unit_between(base, apex, "its apex and base centre coincide, so it has no height");
  const double r = radius_from(in, base, &d);
  return SolidValue{std::make_shared<SolidGeometry>(
      BRepPrimAPI_MakeCone(gp_Ax2(to_gp_pnt(base), to_gp_dir(d)), r, 0.0, (apex - base).norm())
          .Shape())};
}

Value build_cuboid(const BuildInputs& in) {
  const Vec3 a = point_of(in.ref("corner")), b = point_of(in.ref("opposite"));
  const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  const Vec3 ext = hi - lo;
  if (!(ext.minCoeff() > kCoincidence * scale_of(a, b)))
    throw Undefined("its corners agree in a coordinate, so the box is flat");
  return SolidValue{std::make_shared<SolidGeometry>(
      BRepPrimAPI_MakeBox(to_gp_pnt(lo), to_gp_pnt(hi)).Shape())};
}

}  // namespace

void register_conic_solid_ops(OperationRegistry& r) {
  r.add({.name = "circle", .menu = Menu::TwoD, .result = Kind::Circle,
         .fields = {optional(ref_list("through", kPoint, 3, 3, "three points A, B, C")),
                    optional(ref("center", kPoint)), optional(ref("point", kPoint)),
                    optional(ref("plane_point", kPoint))},
         .one_of = {{{"through"}, {"center", "point", "plane_point"}}},
         .build = build_circle,
         .help = "Circle through three points (A -> B -> C), or by centre, point and a third "
                 "point of its plane."});
  r.add({.name = "ellipse", .menu = Menu::TwoD, .result = Kind::Ellipse,
         .fields = {ref("center", kPoint), ref("major", kPoint, "an end of the major axis"),
                    ref("minor", kPoint, "its distance from the major axis is the minor radius")},
         .build = build_ellipse, .help = "Ellipse by centre, major vertex and a minor point."});
  r.add({.name = "sphere", .menu = Menu::ThreeD, .result = Kind::Sphere,
         .fields = {ref("center", kPoint), optional(ref("point", kPoint)),
                    settable(optional(positive("radius", "metres")))},
         .one_of = {{{"point"}, {"radius"}}},
         .build = build_sphere, .help = "Sphere by centre and a point or a radius."});
  r.add({.name = "cylinder", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref_list("axis", kPoint, 2, 2, "axis from A to B"),
                    optional(ref("point", kPoint)), settable(optional(positive("radius")))},
         .one_of = {{{"point"}, {"radius"}}},
         .build = build_cylinder, .help = "Solid cylinder on the axis A-B."});
  r.add({.name = "cone", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref("apex", kPoint), ref("base_center", kPoint),
                    optional(ref("point", kPoint)), settable(optional(positive("radius")))},
         .one_of = {{{"point"}, {"radius"}}},
         .build = build_cone, .help = "Solid cone by apex, base centre and base radius."});
  r.add({.name = "cuboid", .menu = Menu::ThreeD, .result = Kind::Solid,
         .fields = {ref("corner", kPoint), ref("opposite", kPoint)},
         .build = build_cuboid, .help = "Axis-parallel box between two opposite corners."});
}

}  // namespace c3d::ops
