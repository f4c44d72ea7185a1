#include "geometry/intersection_curve.h"

#include <cmath>

#include <Bnd_Box.hxx>
#include <BndLib_Add3dCurve.hxx>
#include <GeomAdaptor_Curve.hxx>

#include "c3d/core/errors.h"
#include "geometry/occt_convert.h"

namespace c3d {

IntersectionCurve::IntersectionCurve(SurfacePtr s1, SurfacePtr s2,
                                     opencascade::handle<Geom_Curve> seed, double first,
                                     double last)
    : s1_(std::move(s1)), s2_(std::move(s2)), seed_(std::move(seed)), first_(first), last_(last) {
  periodic_ = seed_->IsPeriodic() && std::abs((last_ - first_) - seed_->Period()) < 1e-12;
}

SeedJet IntersectionCurve::seed_jet(double t) const {
  gp_Pnt p;
  gp_Vec d1, d2, d3;
  seed_->D3(t, p, d1, d2, d3);
  const gp_Vec d4 = seed_->DN(t, 4);
  return {to_vec3(p), to_vec3(d1), to_vec3(d2), to_vec3(d3), to_vec3(d4)};
}

IntersectionParameters IntersectionCurve::guess_near(const Vec3& q) const {
  return {s1_->nearest_uv(q), s2_->nearest_uv(q)};
}

IntersectionParameters IntersectionCurve::refine_at(double t, const SeedJet& s) const {
  auto r = refine_intersection_in_plane(*s1_, *s2_, s.p, s.d1, guess_near(s.p));
  if (!r)
    throw Undefined("the intersection point could not be refined onto both surfaces here");
  return *r;
  (void)t;
}

CurveJet IntersectionCurve::jet(double t) const {
  const SeedJet s = seed_jet(t);
  return compute_intersection_jet(*s1_, *s2_, refine_at(t, s), s);
}

Vec3 IntersectionCurve::point(double t) const {
  const SeedJet s = seed_jet(t);
  const IntersectionParameters at = refine_at(t, s);
  return s1_->point(at.uv1.x(), at.uv1.y());
}

double IntersectionCurve::nearest_parameter(const Vec3& q) const {
  // Search on the seed (cheap), then polish with Newton on the exact curve.
  const int n = 64;
  double best_t = first_, best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double t = first_ + (last_ - first_) * i / n;
    const double d = (to_vec3(seed_->Value(t)) - q).squaredNorm();
    if (d < best_d) best_d = d, best_t = t;
  }
  double t = best_t;
  const double limit = (last_ - first_) / n;
  for (int it = 0; it < 30; ++it) {
    const CurveJet j = jet(t);
    const Vec3 r = j.p - q;
    const double f = r.dot(j.d1), df = j.d1.squaredNorm() + r.dot(j.d2);
    if (!(df > 0)) break;
    const double next = normalize_parameter(t + std::clamp(-f / df, -limit, limit));
    const bool done = std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t));
    t = next;
    if (done) break;
  }
  return t;
}

Vec3 IntersectionCurve::nearest_point(const Vec3& q) const {
  auto r = refine_intersection_nearest(*s1_, *s2_, q, guess_near(q));
  if (!r) return point(nearest_parameter(q));
  return s1_->point(r->uv1.x(), r->uv1.y());
}

CurveJet IntersectionCurve::jet_near(const Vec3& p, double& distance) const {
  auto r = refine_intersection_nearest(*s1_, *s2_, p, guess_near(p));
  if (!r) return CurveGeometry::jet_near(p, distance);
  const Vec3 x = s1_->point(r->uv1.x(), r->uv1.y());
  distance = (x - p).norm();
  // Orient the local parametrization like the seed near this point.
  const double t = nearest_parameter(x);
  gp_Pnt sp;
  gp_Vec sd;
  seed_->D1(t, sp, sd);
  return compute_intersection_jet(*s1_, *s2_, *r, to_vec3(sd));
}

BBox IntersectionCurve::bbox() const {
  Bnd_Box box;
  BndLib_Add3dCurve::AddOptimal(GeomAdaptor_Curve(seed_, first_, last_), 0.0, box);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  BBox b;
  b.add(Vec3(x0, y0, z0));
  b.add(Vec3(x1, y1, z1));
  return b;
}

}  // namespace c3d
