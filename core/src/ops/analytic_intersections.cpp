#include "ops/analytic_intersections.h"

#include <cmath>

#include "c3d/core/errors.h"
#include "ops/geometry_checks.h"

namespace c3d::ops {

Vec3 intersect_lines(const LineValue& l1, const LineValue& l2) {
  const Vec3 w = l1.point - l2.point;
  const double b = l1.direction.dot(l2.direction);
  const double denom = 1 - b * b;
  if (!(denom > 1e-14)) throw Undefined("the lines are parallel, so they do not meet");
  const double d = l1.direction.dot(w), e = l2.direction.dot(w);
  const double s = (b * e - d) / denom, t = (e - b * d) / denom;
  const Vec3 p1 = l1.point + s * l1.direction, p2 = l2.point + t * l2.direction;
  if ((p1 - p2).norm() > 1e-9 * scale_of(l1.point, l2.point))
    throw Undefined("the lines are skew, so they do not meet");
  return 0.5 * (p1 + p2);
}

namespace {

std::vector<Value> line_plane(const LineValue& l, const PlaneValue& p) {
  const double dn = l.direction.dot(p.normal);
  if (std::abs(dn) < 1e-14) return {};
  return {PointValue{l.point + ((p.point - l.point).dot(p.normal) / dn) * l.direction}};
}

std::vector<Value> plane_plane(const PlaneValue& p, const PlaneValue& q) {
  const Vec3 d = p.normal.cross(q.normal);
  if (d.norm() < 1e-14) return {};
  // The point of the line nearest the first plane's point.
  const double h1 = p.normal.dot(p.point), h2 = q.normal.dot(q.point);
  const double c = p.normal.dot(q.normal), det = 1 - c * c;
  const double a1 = (h1 - h2 * c) / det, a2 = (h2 - h1 * c) / det;
  Vec3 x = a1 * p.normal + a2 * q.normal;
  const Vec3 u = d.normalized();
  x += (p.point - x).dot(u) * u;
  return {LineValue{x, u, {}}};
}

std::vector<Value> plane_sphere(const PlaneValue& p, const SphereValue& s) {
  const double h = (s.center - p.point).dot(p.normal);
  const double r2 = s.radius * s.radius - h * h;
  if (!(r2 > 0)) return {};
  return {CircleValue{s.center - h * p.normal, p.normal, any_perpendicular(p.normal), std::sqrt(r2)}};
}

std::vector<Value> sphere_sphere(const SphereValue& a, const SphereValue& b) {
  const Vec3 d = b.center - a.center;
  const double dist = d.norm();
  if (!(dist > 0)) return {};
  const double x = (dist * dist + a.radius * a.radius - b.radius * b.radius) / (2 * dist);
  const double r2 = a.radius * a.radius - x * x;
  if (!(r2 > 0)) return {};
  const Vec3 n = d / dist;
  return {CircleValue{a.center + x * n, n, any_perpendicular(n), std::sqrt(r2)}};
}

std::vector<Value> line_sphere(const LineValue& l, const SphereValue& s) {
  const Vec3 w = l.point - s.center;
  const double b = w.dot(l.direction), c = w.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0) return {};
  const double r = std::sqrt(disc);
  // Ordered along the line's direction.
  std::vector<Value> out{PointValue{l.point + (-b - r) * l.direction}};
  if (r > 0) out.push_back(PointValue{l.point + (-b + r) * l.direction});
  return out;
}

}  // namespace

std::optional<std::vector<Value>> intersect_analytic(const Value& a, const Value& b) {
  auto* la = std::get_if<LineValue>(&a);
  auto* lb = std::get_if<LineValue>(&b);
  auto* pa = std::get_if<PlaneValue>(&a);
  auto* pb = std::get_if<PlaneValue>(&b);
  auto* sa = std::get_if<SphereValue>(&a);
  auto* sb = std::get_if<SphereValue>(&b);
  if (la && lb) {
    try {
      return std::vector<Value>{PointValue{intersect_lines(*la, *lb)}};
    } catch (const Undefined&) {
      return std::vector<Value>{};
    }
  }
  if (la && pb) return line_plane(*la, *pb);
  if (pa && lb) return line_plane(*lb, *pa);
  if (pa && pb) return plane_plane(*pa, *pb);
  if (pa && sb) return plane_sphere(*pa, *sb);
  if (sa && pb) return plane_sphere(*pb, *sa);
  if (sa && sb) return sphere_sphere(*sa, *sb);
  if (la && sb) return line_sphere(*la, *sb);
  if (sa && lb) return line_sphere(*lb, *sa);
  return std::nullopt;
}

}  // namespace c3d::ops
