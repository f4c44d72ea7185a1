#include "synth/pointing.h"

#include <cmath>

#include "synth/performer.h"

namespace c3d::sim::synth::detail {

namespace {

const std::vector<double>& fractions() {
  static const std::vector<double> f = [] {
    std::vector<double> out = {0.5, 0.3, 0.7, 0.4, 0.6, 0.2, 0.8, 0.1, 0.9};
    for (int i = 1; i < 40; i += 2) out.push_back(i / 40.0);
    return out;
  }();
  return f;
}

Vec3 perpendicular(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(a).normalized();
}

}  // namespace

std::vector<Vec3> candidate_tips(const Value& v) {
  std::vector<Vec3> out;
  if (auto* p = std::get_if<PointValue>(&v)) {
    out.push_back(p->point);
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) out.push_back(p->point + 0.008 * sign * Vec3::Unit(axis));
  } else if (auto* l = std::get_if<LineValue>(&v)) {
    const Vec3 a = l->segment ? l->segment->first : l->point - 0.9 * l->direction;
    const Vec3 b = l->segment ? l->segment->second : l->point + 0.9 * l->direction;
    for (double f : fractions()) out.push_back(a + f * (b - a));
  } else if (auto* pl = std::get_if<PlaneValue>(&v)) {
    const Vec3 u = perpendicular(pl->normal), w = pl->normal.cross(u);
    for (double f : fractions())
      for (double g : {0.15, -0.15, 0.3, -0.3}) out.push_back(pl->point + (f - 0.5) * 0.7 * u + g * w);
  } else if (auto* s = std::get_if<SphereValue>(&v)) {
    for (int i = 0; i < 8; ++i)
      for (int j = 1; j < 8; ++j) {
        const double th = M_PI * j / 8, ph = 2 * M_PI * i / 8 - M_PI / 2;
        out.push_back(s->center + s->radius * Vec3(std::sin(th) * std::cos(ph),
                                                   std::sin(th) * std::sin(ph), std::cos(th)));
      }
  } else if (auto* f = std::get_if<FrameValue>(&v)) {
    for (double k : {0.07, 0.05, 0.09})
      for (const Vec3& a : {f->tangent, f->normal, f->binormal}) out.push_back(f->origin + k * a);
  } else if (auto* k = std::get_if<CurvaturesValue>(&v)) {
    for (double d : {0.07, 0.05, 0.09})
      for (const Vec3& a : {k->dir1, k->dir2, k->normal}) out.push_back(k->point + d * a);
  } else if (CurvePtr cv = as_curve(v)) {
    const double t0 = cv->first_parameter(), t1 = cv->last_parameter();
    for (double f : fractions()) out.push_back(cv->point(t0 + f * (t1 - t0)));
  } else if (SurfacePtr sf = as_surface(v)) {
    const ParameterBounds b = sf->bounds();
    for (double f : fractions())
      for (double g : {0.5, 0.3, 0.7, 0.15, 0.85})
        out.push_back(sf->point(b.u0 + f * (b.u1 - b.u0), b.v0 + g * (b.v1 - b.v0)));
  } else if (auto* so = std::get_if<SolidValue>(&v)) {
    for (double f : {0.5, 0.3, 0.7})
      for (const SurfacePtr& face : so->solid->faces()) {
        const ParameterBounds b = face->bounds();
        out.push_back(face->point(b.u0 + f * (b.u1 - b.u0), b.v0 + 0.5 * (b.v1 - b.v0)));
      }
  }
  return out;
}

std::optional<Vec3> tip_for(Performer& p, int64_t user, const std::string& id) {
  interaction::InteractionLayer& layer = p.layer();
  auto o = layer.construction().find(id);
  if (!o || !o->evaluation.defined()) return std::nullopt;
  for (const Vec3& c : candidate_tips(*o->evaluation.value)) {
    if (!c.allFinite()) continue;
    const Vec3 tip = p.desktop() ? p.reachable(user, c) : c;
    if (p.at_any_pip(tip)) continue;
    auto hit = layer.pick(user, tip);
    if (hit && hit->id == id) return tip;
  }
  return std::nullopt;
}

}  // namespace c3d::sim::synth::detail
