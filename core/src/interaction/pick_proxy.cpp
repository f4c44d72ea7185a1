#include "pick_proxy.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "c3d/core/dupin_indicatrix_curve.h"
#include "c3d/core/errors.h"
#include "c3d/core/interaction/picking.h"

namespace c3d::interaction::detail {

namespace {

constexpr double kLineHalfLength = kLinePickHalfLength;
constexpr int kPolylineChunk = 8;           // segments per chunk
constexpr int kGridChunk = 4;               // cells per chunk side
constexpr int kSurfaceCells = 32;           // per side of a surface's grid
constexpr int kFaceCells = 12;              // per side of a solid face's grid

PickProxy point_proxy(const Vec3& p) {
  PickProxy x;
  x.shape = PickProxy::Shape::Point;
  x.pick_class = 0;
  x.center = p;
  x.box.add(p);
  return x;
}

/// Segments from `origin` along each axis, kAxisPickLength long.
PickProxy axes_proxy(const Vec3& origin, std::initializer_list<Vec3> axes) {
  PickProxy x;
  x.shape = PickProxy::Shape::Segments;
  for (const Vec3& a : axes) {
    const Vec3 end = origin + kAxisPickLength * a;
    x.points.push_back(origin);
    x.points.push_back(end);
    x.box.add(origin);
    x.box.add(end);
  }
  return x;
}

void add_chunks(std::vector<Chunk>& chunks, std::size_t primitives, int per_chunk,
                const auto& box_of_primitive) {
  for (std::size_t b = 0; b < primitives; b += per_chunk) {
    Chunk c;
    c.begin = static_cast<uint32_t>(b);
    c.end = static_cast<uint32_t>(std::min(primitives, b + per_chunk));
    for (uint32_t i = c.begin; i < c.end; ++i) c.box.add(box_of_primitive(i));
    chunks.push_back(c);
  }
}

PickProxy polyline_proxy(const CurveGeometry& curve) {
  double t0 = curve.first_parameter(), t1 = curve.last_parameter();
  if (curve.is_unbounded()) {
    t0 = std::max(t0, -kLineHalfLength);
    t1 = std::min(t1, kLineHalfLength);
  }
  const int n = std::clamp(128 + 4 * static_cast<int>(curve.breakpoints().size()), 128, 2048);
  PickProxy x;
  x.shape = PickProxy::Shape::Polyline;
  x.points.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = curve.point(t0 + (t1 - t0) * i / n);
    x.points.push_back(p);
    x.box.add(p);
  }
  add_chunks(x.chunks, x.points.size() - 1, kPolylineChunk, [&](uint32_t i) {
    BBox b;
    b.add(x.points[i]);
    b.add(x.points[i + 1]);
    return b;
  });
  return x;
}

/// Disjoint branches (the Dupin indicatrix at a hyperbolic or parabolic
/// point) as segments, so that nothing between two branches is pickable.
PickProxy branches_proxy(const DupinIndicatrixCurve& curve) {
  constexpr int kPerBranch = 128;
  PickProxy x;
  x.shape = PickProxy::Shape::Segments;
  for (int b = 0; b < curve.branch_count(); ++b) {
    Vec3 prev = curve.point(b);
    x.box.add(prev);
    for (int i = 1; i <= kPerBranch; ++i) {
      const Vec3 p = curve.point(i == kPerBranch ? std::nextafter(b + 1.0, 0.0) : b + double(i) / kPerBranch);
      x.points.push_back(prev);
      x.points.push_back(p);
      x.box.add(p);
      prev = p;
    }
  }
  return x;
}

PointGrid sample_grid(const SurfaceGeometry& s, int cells) {
  ParameterBounds b = s.bounds();
  if (s.is_unbounded()) {
    b.u0 = std::max(b.u0, -kPlanePickRadius);
    b.u1 = std::min(b.u1, kPlanePickRadius);
    b.v0 = std::max(b.v0, -kPlanePickRadius);
    b.v1 = std::min(b.v1, kPlanePickRadius);
  }
  PointGrid g;
  g.rows = g.cols = cells + 1;
  g.points.reserve(static_cast<std::size_t>(g.rows) * g.cols);
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j)
      g.points.push_back(
          s.point(b.u0 + (b.u1 - b.u0) * i / cells, b.v0 + (b.v1 - b.v0) * j / cells));
  // Chunks of kGridChunk x kGridChunk cells; cell index i * cells + j.
  for (int i0 = 0; i0 < cells; i0 += kGridChunk)
    for (int j0 = 0; j0 < cells; j0 += kGridChunk) {
      Chunk c;
      c.begin = static_cast<uint32_t>(i0 * cells + j0);
      const int i1 = std::min(cells, i0 + kGridChunk), j1 = std::min(cells, j0 + kGridChunk);
      c.end = static_cast<uint32_t>((i1 - i0) << 16 | (j1 - j0));  // block size, packed
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) c.box.add(g.at(i, j));
      g.chunks.push_back(c);
    }
  return g;
}

PickProxy grids_proxy(const std::vector<SurfacePtr>& surfaces, int cells) {
  PickProxy x;
  x.shape = PickProxy::Shape::Grids;
  x.pick_class = 2;
  for (const SurfacePtr& s : surfaces) {
    x.grids.push_back(sample_grid(*s, cells));
    for (const Chunk& c : x.grids.back().chunks) x.box.add(c.box);
  }
  return x;
}

struct ProxyMaker {
  std::optional<PickProxy> operator()(const PointValue& v) const { return point_proxy(v.point); }
  std::optional<PickProxy> operator()(const LineValue& v) const {
    PickProxy x;
    x.shape = PickProxy::Shape::Segments;
    const Vec3 a = v.segment ? v.segment->first : v.point - kLineHalfLength * v.direction;
    const Vec3 b = v.segment ? v.segment->second : v.point + kLineHalfLength * v.direction;
    x.points = {a, b};
    x.box.add(a);
    x.box.add(b);
    return x;
  }
  std::optional<PickProxy> operator()(const PlaneValue& v) const {
    PickProxy x;
    x.shape = PickProxy::Shape::Disc;
    x.pick_class = 2;
    x.center = v.point;
    x.normal = v.normal;
    x.radius = kPlanePickRadius;
    x.box.add(v.point - Vec3::Constant(kPlanePickRadius));
    x.box.add(v.point + Vec3::Constant(kPlanePickRadius));
    return x;
  }
  std::optional<PickProxy> operator()(const CircleValue& v) const {
    PickProxy x;
    x.shape = PickProxy::Shape::Circle;
    x.center = v.center;
    x.normal = v.normal;
    x.radius = v.radius;
    x.box.add(v.center - Vec3::Constant(v.radius));
    x.box.add(v.center + Vec3::Constant(v.radius));
    return x;
  }
  std::optional<PickProxy> operator()(const EllipseValue& v) const {
    return polyline_proxy(*as_curve(Value{v}));
  }
  std::optional<PickProxy> operator()(const SphereValue& v) const {
    PickProxy x;
    x.shape = PickProxy::Shape::Sphere;
    x.pick_class = 2;
    x.center = v.center;
    x.radius = v.radius;
    x.box.add(v.center - Vec3::Constant(v.radius));
    x.box.add(v.center + Vec3::Constant(v.radius));
    return x;
  }
  std::optional<PickProxy> operator()(const FrameValue& v) const {
    return axes_proxy(v.origin, {v.tangent, v.normal, v.binormal});
  }
  std::optional<PickProxy> operator()(const CurvaturesValue& v) const {
    return axes_proxy(v.point, {v.dir1, v.dir2, v.normal});
  }
  std::optional<PickProxy> operator()(const ScalarValue&) const { return std::nullopt; }
  std::optional<PickProxy> operator()(const CurveValue& v) const {
    if (!v.curve) return std::nullopt;
    if (const auto* d = dynamic_cast<const DupinIndicatrixCurve*>(v.curve.get()); d && d->branch_count() > 1)
      return branches_proxy(*d);
    return polyline_proxy(*v.curve);
  }
  std::optional<PickProxy> operator()(const SurfaceValue& v) const {
    if (!v.surface) return std::nullopt;
    return grids_proxy({v.surface}, kSurfaceCells);
  }
  std::optional<PickProxy> operator()(const SolidValue& v) const {
    if (!v.solid || v.solid->faces().empty()) return std::nullopt;
    return grids_proxy(v.solid->faces(), kFaceCells);
  }
};

struct SameValue {
  bool operator()(const PointValue& a, const PointValue& b) const { return a.point == b.point; }
  bool operator()(const LineValue& a, const LineValue& b) const {
    return a.point == b.point && a.direction == b.direction && a.segment == b.segment;
  }
  bool operator()(const PlaneValue& a, const PlaneValue& b) const {
    return a.point == b.point && a.normal == b.normal;
  }
  bool operator()(const CircleValue& a, const CircleValue& b) const {
    return a.center == b.center && a.normal == b.normal && a.x_axis == b.x_axis &&
           a.radius == b.radius;
  }
  bool operator()(const EllipseValue& a, const EllipseValue& b) const {
    return a.center == b.center && a.normal == b.normal && a.major_direction == b.major_direction &&
           a.major_radius == b.major_radius && a.minor_radius == b.minor_radius;
  }
  bool operator()(const SphereValue& a, const SphereValue& b) const {
    return a.center == b.center && a.radius == b.radius;
  }
  bool operator()(const FrameValue& a, const FrameValue& b) const {
    return a.origin == b.origin && a.tangent == b.tangent && a.normal == b.normal &&
           a.binormal == b.binormal;
  }
  bool operator()(const CurvaturesValue& a, const CurvaturesValue& b) const {
    return a.point == b.point && a.dir1 == b.dir1 && a.dir2 == b.dir2 && a.normal == b.normal;
  }
  bool operator()(const ScalarValue& a, const ScalarValue& b) const { return a.value == b.value; }
  bool operator()(const CurveValue& a, const CurveValue& b) const { return a.curve == b.curve; }
  bool operator()(const SurfaceValue& a, const SurfaceValue& b) const {
    return a.surface == b.surface;
  }
  bool operator()(const SolidValue& a, const SolidValue& b) const { return a.solid == b.solid; }
  template <class A, class B>
  bool operator()(const A&, const B&) const {
    return false;
  }
};

double grid_squared_distance(const PointGrid& g, const Vec3& q, double& best) {
  const int cells = g.cols - 1;
  for (const Chunk& c : g.chunks) {
    if (squared_distance_to_box(q, c.box) > best) continue;
    const int i0 = static_cast<int>(c.begin) / cells, j0 = static_cast<int>(c.begin) % cells;
    const int ni = static_cast<int>(c.end >> 16), nj = static_cast<int>(c.end & 0xffff);
    for (int i = i0; i < i0 + ni; ++i)
      for (int j = j0; j < j0 + nj; ++j) {
        const Vec3 &p00 = g.at(i, j), &p10 = g.at(i + 1, j), &p11 = g.at(i + 1, j + 1),
                   &p01 = g.at(i, j + 1);
        best = std::min(best, squared_distance_to_triangle(q, p00, p10, p11));
        best = std::min(best, squared_distance_to_triangle(q, p00, p11, p01));
      }
  }
  return best;
}

}  // namespace

double squared_distance_to_box(const Vec3& q, const BBox& b) {
  if (b.is_empty()) return std::numeric_limits<double>::infinity();
  const Vec3 d = (b.min - q).cwiseMax(q - b.max).cwiseMax(Vec3::Zero());
  return d.squaredNorm();
}

double squared_distance_to_segment(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0 ? (q - a).dot(ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (a + s * ab - q).squaredNorm();
}

// Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
double squared_distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return (a + v * ab - p).squaredNorm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return (a + w * ac - p).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (b + w * (c - b) - p).squaredNorm();
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) {  // degenerate triangle: its edges
    return std::min({squared_distance_to_segment(p, a, b), squared_distance_to_segment(p, b, c),
                     squared_distance_to_segment(p, a, c)});
  }
  const double v = vb / denom, w = vc / denom;
  return (a + v * ab + w * ac - p).squaredNorm();
}

double PickProxy::squared_distance(const Vec3& q, double limit2) const {
  switch (shape) {
    case Shape::Point: return (q - center).squaredNorm();
    case Shape::Segments: {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < points.size(); i += 2)
        best = std::min(best, squared_distance_to_segment(q, points[i], points[i + 1]));
      return best;
    }
    case Shape::Disc: {
      const Vec3 d = q - center;
      const double h = d.dot(normal);
      const double rho = (d - h * normal).norm();
      const double out = std::max(0.0, rho - radius);
      return h * h + out * out;
    }
    case Shape::Circle: {
      const Vec3 d = q - center;
      const double h = d.dot(normal);
      const double rho = (d - h * normal).norm();
      return h * h + (rho - radius) * (rho - radius);
    }
    case Shape::Sphere: {
      const double e = (q - center).norm() - radius;
      return e * e;
    }
    case Shape::Polyline: {
      double best = limit2;
      bool found = false;
      for (const Chunk& c : chunks) {
        if (squared_distance_to_box(q, c.box) > best) continue;
        for (uint32_t i = c.begin; i < c.end; ++i) {
          const double d = squared_distance_to_segment(q, points[i], points[i + 1]);
          if (d <= best) {
            best = d;
            found = true;
          }
        }
      }
      return found ? best : std::nextafter(limit2, std::numeric_limits<double>::infinity());
    }
    case Shape::Grids: {
      const double start = std::nextafter(limit2, std::numeric_limits<double>::infinity());
      double best = start;
      for (const PointGrid& g : grids) grid_squared_distance(g, q, best);
      return best;
    }
  }
  return std::numeric_limits<double>::infinity();
}

std::optional<PickProxy> make_proxy(const Value& v) {
  try {
    std::optional<PickProxy> p = std::visit(ProxyMaker{}, v);
    if (p && (p->box.is_empty() || !p->box.min.allFinite() || !p->box.max.allFinite()))
      return std::nullopt;
    return p;
  } catch (const Error&) {
    return std::nullopt;  // geometry that cannot be sampled is not pickable
  }
}

bool same_value(const Value& a, const Value& b) { return std::visit(SameValue{}, a, b); }

}  // namespace c3d::interaction::detail
