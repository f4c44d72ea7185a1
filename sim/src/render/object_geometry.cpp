#include "object_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>


#include "c3d/core/curve_differential_geometry.h"
#include "c3d/core/dupin_indicatrix_curve.h"
#include "c3d/core/errors.h"
#include "c3d/core/operation_registry.h"
#include "c3d/core/surface_differential_geometry.h"
#include "c3d/core/triangle_mesh.h"
#include "c3d/sim/render/curve_sampling.h"
#include "mesh_primitives.h"

namespace c3d::sim::render::detail {

namespace {

constexpr double kPi = std::numbers::pi;
const Color kTangentColor{0.90f, 0.15f, 0.15f, 1}, kNormalColor{0.15f, 0.80f, 0.20f, 1},
    kBinormalColor{0.20f, 0.40f, 1.00f, 1};

RenderMeshPtr share(RenderMesh m) { return std::make_shared<const RenderMesh>(std::move(m)); }
Segments share(std::vector<Eigen::Vector3f> s) {
  return std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(s));
}

double deflection_for(const BBox& box, const DisplayOptions& o) {
  return std::max(o.min_deflection, o.relative_deflection * box.diagonal());
}

/// Iso-parameter curves of a bounded surface (the wireframe look of the
/// highlight on surfaces): `count` in each direction.
void append_iso_lines(std::vector<Eigen::Vector3f>& seg, const SurfaceGeometry& s, int count) {
  const ParameterBounds b = s.bounds();
  constexpr int kSamples = 48;
  for (int dir = 0; dir < 2; ++dir)
    for (int i = 0; i <= count; ++i) {
      std::vector<Vec3> pts;
      for (int k = 0; k <= kSamples; ++k) {
        const double a = static_cast<double>(i) / count, c = static_cast<double>(k) / kSamples;
        const double u = b.u0 + (b.u1 - b.u0) * (dir == 0 ? a : c);
        const double v = b.v0 + (b.v1 - b.v0) * (dir == 0 ? c : a);
        pts.push_back(s.point(u, v));
      }
      append_polyline(seg, pts, false);
    }
}

/// Blue (negative) - white (zero) - red (positive), |value| / range clamped to 1.
Color diverging(double value, double range) {
  const float t = static_cast<float>(std::clamp(value / range, -1.0, 1.0));
  if (t >= 0) return {1.0f, 1.0f - 0.85f * t, 1.0f - 0.85f * t, 1};
  return {1.0f + 0.85f * t, 1.0f + 0.6f * t, 1.0f, 1};
}

/// A parametric grid of the surface with per-vertex colour by curvature
/// (exact jets: core's principal curvatures); singular points grey.
RenderMesh curvature_colored_mesh(const SurfaceGeometry& s, SurfaceColoring coloring) {
  constexpr int kN = 64;
  const ParameterBounds b = s.bounds();
  RenderMesh m;
  std::vector<double> values;
  std::vector<bool> valid;
  for (int i = 0; i <= kN; ++i)
    for (int j = 0; j <= kN; ++j) {
      const double u = b.u0 + (b.u1 - b.u0) * i / kN, v = b.v0 + (b.v1 - b.v0) * j / kN;
      const SurfaceJet jet = s.jet(u, v);
      m.positions.push_back(jet.p.cast<float>());
      try {
        const PrincipalCurvatures pc = compute_principal_curvatures(jet);
        m.normals.push_back(pc.normal.cast<float>());
        values.push_back(coloring == SurfaceColoring::Gaussian ? pc.gaussian : pc.mean);
        valid.push_back(std::isfinite(values.back()));
      } catch (const Error&) {
        const Vec3 n = jet.du.cross(jet.dv);
        m.normals.push_back(n.norm() > 0 ? n.normalized().cast<float>() : Eigen::Vector3f(0, 0, 1));
        values.push_back(0);
        valid.push_back(false);
      }
    }
  double range = 0;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (valid[k]) range = std::max(range, std::abs(values[k]));
  if (range <= 1e-12) range = 1;
  for (std::size_t k = 0; k < values.size(); ++k)
    m.colors.push_back(valid[k] ? diverging(values[k], range) : Color{0.5f, 0.5f, 0.5f, 1});
  const uint32_t row = kN + 1;
  for (uint32_t i = 0; i < kN; ++i)
    for (uint32_t j = 0; j < kN; ++j) {
      const uint32_t a = i * row + j;
      m.triangles.push_back({a, a + row, a + row + 1});
      m.triangles.push_back({a, a + row + 1, a + 1});
    }
  return m;
}

/// Rhino's curvature graph: hairs along -n of length proportional to the
/// curvature (the largest is comb_length), and the curve through their tips.
Segments curvature_comb(const CurveGeometry& c, const CurveSamples& s, const DisplayOptions& o) {
  const std::size_t step = std::max<std::size_t>(1, s.parameters.size() / 160);
  std::vector<Vec3> base, dirs;
  std::vector<double> ks;
  for (std::size_t i = 0; i < s.parameters.size(); i += step) {
    const CurveJet j = c.jet(s.parameters[i]);
    const double k = compute_curvature(j);
    Vec3 n = Vec3::Zero();
    if (k > 1e-12) {
      try {
        n = compute_frenet_frame(j).normal;
      } catch (const Error&) {
      }
    }
    base.push_back(j.p);
    dirs.push_back(-n);
    ks.push_back(std::isfinite(k) ? k : 0.0);
  }
  const double kmax = ks.empty() ? 0 : *std::max_element(ks.begin(), ks.end());
  std::vector<Eigen::Vector3f> seg;
  if (kmax <= 1e-9) return share(std::move(seg));
  const double scale = o.comb_length * o.size_scale / kmax;
  std::vector<Vec3> tips;
  for (std::size_t i = 0; i < base.size(); ++i) {
    tips.push_back(base[i] + dirs[i] * ks[i] * scale);
    seg.push_back(base[i].cast<float>());
    seg.push_back(tips.back().cast<float>());
  }
  append_polyline(seg, tips, s.closed);
  return share(std::move(seg));
}

ObjectGeometry tube_of_curve(const CurveGeometry& c, const DisplayOptions& o, double first,
                             double last, bool comb) {
  const double r = o.tube_radius * o.size_scale;
  const CurveSamples s = sample_curve(c, std::max(1e-5, 0.15 * r), first, last);
  ObjectGeometry g;
  g.tubes = true;
  g.bodies.push_back({share(tube_mesh(s.points, r, 8, s.closed)), std::nullopt});
  g.overlay_mesh = share(tube_mesh(s.points, r * 2.5, 6, s.closed));
  if (comb) g.comb = curvature_comb(c, s, o);
  g.label_anchor = s.points[s.points.size() / 2];
  return g;
}

/// A curve of disjoint branches (the Dupin indicatrix at a hyperbolic or
/// parabolic point): one tube per branch, so that no tube joins two branches
/// (no curvature comb: the branches are conics the student sees whole).
ObjectGeometry tubes_of_branches(const DupinIndicatrixCurve& c, const DisplayOptions& o) {
  ObjectGeometry g = tube_of_curve(c, o, 0.0, std::nextafter(1.0, 0.0), false);
  RenderMesh overlay = *g.overlay_mesh;
  for (int i = 1; i < c.branch_count(); ++i) {
    const ObjectGeometry b = tube_of_curve(c, o, i, std::nextafter(i + 1.0, 0.0), false);
    g.bodies.insert(g.bodies.end(), b.bodies.begin(), b.bodies.end());
    append(overlay, *b.overlay_mesh);
  }
  g.overlay_mesh = share(std::move(overlay));
  return g;
}

void add_axes(ObjectGeometry& g, const Vec3& o, const Vec3 axes[3], const Color colors[3],
              const DisplayOptions& opt) {
  const double len = opt.arrow_length * opt.size_scale, r = 0.25 * opt.tube_radius * opt.size_scale + 0.0008 * opt.size_scale;
  std::vector<Eigen::Vector3f> seg;
  for (int i = 0; i < 3; ++i) {
    if (!axes[i].allFinite() || axes[i].norm() < 1e-12) continue;
    const Vec3 tip = o + len * axes[i].normalized();
    g.bodies.push_back({share(arrow_mesh(o, tip, r * 1.6)), colors[i]});
    seg.push_back(o.cast<float>());
    seg.push_back(tip.cast<float>());
  }
  g.bodies.push_back({share(sphere_mesh(o, r * 3.0, 12, 6)), std::nullopt});
  g.overlay_lines = share(std::move(seg));
  g.label_anchor = o;
}

ObjectGeometry sphere_geometry(const Vec3& c, double radius, bool transparent) {
  ObjectGeometry g;
  g.bodies.push_back({share(sphere_mesh(c, radius, 64, 32)), std::nullopt});
  g.opacity = transparent ? 0.3f : 1.0f;
  g.overlay_mesh = share(sphere_mesh(c, radius * 1.003, 24, 12));
  g.label_anchor = c + Vec3(0, 0, radius);
  return g;
}

/// The circles and spheres of the Diffgeo menu touch a curve or surface at a
/// point (the curvature circle, the osculating and Meusnier spheres): the
/// spheres are drawn see-through, the circle with its centre marked.
bool touches_at_a_point(const std::string& op) {
  const OperationSpec* spec = OperationRegistry::builtin().find(op);
  return spec && spec->menu == Menu::Diffgeo;
}

std::optional<ObjectGeometry> build(const Value& value, const std::string& op, const DisplayOptions& o) {
  const double pr = o.point_radius * o.size_scale;
  if (const auto* p = std::get_if<PointValue>(&value)) {
    ObjectGeometry g;
    g.tubes = true;
    g.bodies.push_back({share(sphere_mesh(p->point, pr, 16, 8)), std::nullopt});
    g.overlay_mesh = share(sphere_mesh(p->point, pr * 1.7, 10, 6));
    g.label_anchor = p->point;
    return g;
  }
  if (const auto* l = std::get_if<LineValue>(&value)) {
    const Vec3 a = l->segment ? l->segment->first : l->point - o.line_half_length * l->direction;
    const Vec3 b = l->segment ? l->segment->second : l->point + o.line_half_length * l->direction;
    ObjectGeometry g;
    g.tubes = true;
    const double r = o.tube_radius * o.size_scale;
    std::vector<Vec3> path;
    for (int i = 0; i <= 16; ++i) path.push_back(a + (b - a) * (i / 16.0));  // dashes need rings
    g.bodies.push_back({share(tube_mesh(path, r, 8)), std::nullopt});
    g.overlay_mesh = share(tube_mesh({a, b}, r * 2.2, 6));
    g.label_anchor = 0.5 * (a + b);
    return g;
  }
  if (const auto* pl = std::get_if<PlaneValue>(&value)) {
    ObjectGeometry g;
    const double r = o.plane_radius;
    g.bodies.push_back({share(disc_mesh(pl->point, pl->normal, r, 96)), std::nullopt});
    g.opacity = o.plane_opacity;
    Vec3 u, v;
    orthonormal_basis(pl->normal.normalized(), u, v);
    std::vector<Vec3> rim;
    for (int k = 0; k < 96; ++k) {
      const double a = 2 * kPi * k / 96;
      rim.push_back(pl->point + r * (std::cos(a) * u + std::sin(a) * v));
    }
    std::vector<Eigen::Vector3f> seg;
    append_polyline(seg, rim, true);
    g.outline = share(seg);
    // Highlight: the rim and two diameters.
    for (const Vec3& d : {u, v}) {
      seg.push_back((pl->point - r * d).cast<float>());
      seg.push_back((pl->point + r * d).cast<float>());
    }
    g.overlay_lines = share(std::move(seg));
    g.label_anchor = pl->point + r * 0.7 * u;
    return g;
  }
  if (const auto* c = std::get_if<CircleValue>(&value)) {
    CurvePtr curve = as_curve(value);
    if (!curve) return std::nullopt;
    ObjectGeometry g = tube_of_curve(*curve, o, curve->first_parameter(), curve->last_parameter(), o.curvature_comb);
    if (touches_at_a_point(op)) {  // its centre, small: where the osculating circle is centred
      g.bodies.push_back({share(sphere_mesh(c->center, pr * 0.6, 12, 6)), std::nullopt});
    }
    return g;
  }
  if (std::holds_alternative<EllipseValue>(value) || std::holds_alternative<CurveValue>(value)) {
    CurvePtr curve = as_curve(value);
    if (!curve) return std::nullopt;
    if (const auto* d = dynamic_cast<const DupinIndicatrixCurve*>(curve.get()); d && d->branch_count() > 1)
      return tubes_of_branches(*d, o);
    double t0 = curve->first_parameter(), t1 = curve->last_parameter();
    if (curve->is_unbounded() || !std::isfinite(t0) || !std::isfinite(t1)) {
      const double t = 0.5 * ((std::isfinite(t0) ? t0 : 0.0) + (std::isfinite(t1) ? t1 : 0.0));
      t0 = t - o.line_half_length;
      t1 = t + o.line_half_length;
    }
    return tube_of_curve(*curve, o, t0, t1, o.curvature_comb);
  }
  if (const auto* s = std::get_if<SphereValue>(&value)) {
    const bool osculating = touches_at_a_point(op);
    return sphere_geometry(s->center, s->radius, osculating);
  }
  if (const auto* f = std::get_if<FrameValue>(&value)) {
    ObjectGeometry g;
    const Vec3 axes[3] = {f->tangent, f->normal, f->binormal};
    const Color colors[3] = {kTangentColor, kNormalColor, kBinormalColor};
    add_axes(g, f->origin, axes, colors, o);
    return g;
  }
  if (const auto* k = std::get_if<CurvaturesValue>(&value)) {
    ObjectGeometry g;
    const Vec3 axes[3] = {k->dir1, k->dir2, k->normal};
    const Color colors[3] = {kTangentColor, kNormalColor, kBinormalColor};
    add_axes(g, k->point, axes, colors, o);
    return g;
  }
  if (const auto* sv = std::get_if<SurfaceValue>(&value)) {
    if (!sv->surface || sv->surface->is_unbounded()) return std::nullopt;
    const SurfaceGeometry& s = *sv->surface;
    ObjectGeometry g;
    if (o.surface_coloring != SurfaceColoring::Plain)
      g.bodies.push_back({share(curvature_colored_mesh(s, o.surface_coloring)), std::nullopt});
    else
      g.bodies.push_back({share(from_triangle_mesh(triangulate(s.to_face(), deflection_for(s.cached_bbox(), o)))),
                          std::nullopt});
    std::vector<Eigen::Vector3f> seg;
    append_iso_lines(seg, s, 12);
    g.overlay_lines = share(std::move(seg));
    const ParameterBounds b = s.bounds();
    g.label_anchor = s.point(0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1));
    g.opacity = o.surface_opacity;
    g.lighter = true;
    return g;
  }
  if (const auto* so = std::get_if<SolidValue>(&value)) {
    if (!so->solid) return std::nullopt;
    ObjectGeometry g;
    RenderMesh body = from_triangle_mesh(triangulate(so->solid->shape(), deflection_for(so->solid->bbox(), o)));
    g.overlay_mesh = share(body);
    g.bodies.push_back({share(std::move(body)), std::nullopt});
    const BBox b = so->solid->bbox();
    g.label_anchor = Vec3(0.5 * (b.min + b.max).x(), 0.5 * (b.min + b.max).y(), b.max.z());
    g.opacity = o.surface_opacity;
    g.lighter = true;
    return g;
  }
  return std::nullopt;  // scalars
}

}  // namespace

std::optional<ObjectGeometry> build_object_geometry(const Value& value, const std::string& op,
                                                    const DisplayOptions& options) {
  if (!is_finite(value)) return std::nullopt;
  try {
    auto g = build(value, op, options);
    if (g && g->bodies.empty()) return std::nullopt;
    return g;
  } catch (const Error&) {  // degenerate geometry, or core's mesher failed on it: not shown
    return std::nullopt;
  }
}

namespace {
bool eq(const PointValue& a, const PointValue& b) { return a.point == b.point; }
bool eq(const LineValue& a, const LineValue& b) {
  return a.point == b.point && a.direction == b.direction && a.segment == b.segment;
}
bool eq(const PlaneValue& a, const PlaneValue& b) { return a.point == b.point && a.normal == b.normal; }
bool eq(const CircleValue& a, const CircleValue& b) {
  return a.center == b.center && a.normal == b.normal && a.x_axis == b.x_axis && a.radius == b.radius;
}
bool eq(const EllipseValue& a, const EllipseValue& b) {
  return a.center == b.center && a.normal == b.normal && a.major_direction == b.major_direction &&
         a.major_radius == b.major_radius && a.minor_radius == b.minor_radius;
}
bool eq(const SphereValue& a, const SphereValue& b) { return a.center == b.center && a.radius == b.radius; }
bool eq(const FrameValue& a, const FrameValue& b) {
  return a.origin == b.origin && a.tangent == b.tangent && a.normal == b.normal && a.binormal == b.binormal;
}
bool eq(const CurvaturesValue& a, const CurvaturesValue& b) {
  return a.point == b.point && a.dir1 == b.dir1 && a.dir2 == b.dir2 && a.normal == b.normal;
}
bool eq(const ScalarValue& a, const ScalarValue& b) { return a.value == b.value; }
bool eq(const CurveValue& a, const CurveValue& b) { return a.curve == b.curve; }
bool eq(const SurfaceValue& a, const SurfaceValue& b) { return a.surface == b.surface; }
bool eq(const SolidValue& a, const SolidValue& b) { return a.solid == b.solid; }
}  // namespace

bool same_geometry(const Value& a, const Value& b) {
  if (a.index() != b.index()) return false;
  return std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        return eq(x, std::get<T>(b));
      },
      a);
}

}  // namespace c3d::sim::render::detail
