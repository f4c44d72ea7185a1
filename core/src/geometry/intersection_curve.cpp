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

const std::vector<IntersectionCurve::Sample>& IntersectionCurve::samples() const {
  std::call_once(samples_once_, [this] {
    constexpr int kSamples = 48;
    std::optional<IntersectionParameters> previous;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = first_ + (last_ - first_) * i / kSamples;
      const SeedJet s = seed_jet(t);
      IntersectionParameters guess =
          previous ? *previous : IntersectionParameters{s1_->nearest_uv(s.p), s2_->nearest_uv(s.p)};
      auto r = refine_intersection_in_plane(*s1_, *s2_, s.p, s.d1, guess);
      if (!r) r = refine_intersection_in_plane(
                  *s1_, *s2_, s.p, s.d1, {s1_->nearest_uv(s.p), s2_->nearest_uv(s.p)});
      if (!r) continue;
      previous = r;
      samples_.push_back({t, s1_->point(r->uv1.x(), r->uv1.y()), *r});
    }
  });
  return samples_;
}

IntersectionParameters IntersectionCurve::guess_near(const Vec3& q) const {
  const auto& s = samples();
  const Sample* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Sample& x : s) {
    const double d = (x.p - q).squaredNorm();
    if (d < best_d) best_d = d, best = &x;
  }
  // A sample of this part close to q is the best start; a q far from the part
  // (another branch of the same two surfaces) starts from the surfaces' own
  // nearest points, so that it converges to the branch through q.
  const double scale = std::max(1.0, cached_bbox().diagonal());
  if (best && std::sqrt(best_d) <= 1e-2 * scale) return best->at;
  return {s1_->nearest_uv(q), s2_->nearest_uv(q)};
}

double IntersectionCurve::seed_parameter_near(const Vec3& q) const {
  const auto& s = samples();
  double t = s.empty() ? first_ : s.front().t;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Sample& x : s) {
    const double d = (x.p - q).squaredNorm();
    if (d < best_d) best_d = d, t = x.t;
  }
  // A few Newton steps on the seed alone.
  for (int it = 0; it < 8; ++it) {
    gp_Pnt p;
    gp_Vec d1, d2;
    seed_->D2(t, p, d1, d2);
    const Vec3 r = to_vec3(p) - q;
    const double f = r.dot(to_vec3(d1)), df = d1.SquareMagnitude() + r.dot(to_vec3(d2));
    if (!(df > 0)) break;
    t = normalize_parameter(t - f / df);
  }
  return t;
}

IntersectionParameters IntersectionCurve::refine_at(const SeedJet& s) const {
  auto r = refine_intersection_in_plane(*s1_, *s2_, s.p, s.d1, guess_near(s.p));
  if (!r)
    throw Undefined("the intersection point could not be refined onto both surfaces here");
  return *r;
}

CurveJet IntersectionCurve::jet(double t) const {
  const SeedJet s = seed_jet(t);
  return compute_intersection_jet(*s1_, *s2_, refine_at(s), s);
}

Vec3 IntersectionCurve::point(double t) const {
  const SeedJet s = seed_jet(t);
  const IntersectionParameters at = refine_at(s);
  return s1_->point(at.uv1.x(), at.uv1.y());
}

double IntersectionCurve::nearest_parameter(const Vec3& q) const {
  // Start from the seed (cheap), then polish with Newton on the exact curve.
  const double best_t = seed_parameter_near(q);
  const int n = 64;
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
  const double t = seed_parameter_near(x);
  gp_Pnt sp;
  gp_Vec sd;
  seed_->D1(t, sp, sd);
  return compute_intersection_jet(*s1_, *s2_, *r, to_vec3(sd));
}

namespace {

bool refines_at(const CurveGeometry& c, double t) {
  try {
    (void)c.point(t);
    return true;
  } catch (const Undefined&) {
    return false;
  }
}

/// The parameter between `bad` (fails) and `good` (refines) where refining
/// starts to succeed, on the good side.
double refinable_limit(const CurveGeometry& c, double bad, double good) {
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (bad + good);
    (refines_at(c, mid) ? good : bad) = mid;
  }
  return good;
}

}  // namespace

std::shared_ptr<const IntersectionCurve> refinable_stretch(std::shared_ptr<const IntersectionCurve> part) {
  const double first = part->first_parameter(), last = part->last_parameter();
  const bool first_ok = refines_at(*part, first), last_ok = refines_at(*part, last);
  if (first_ok && last_ok) return part;
  // Start each search from the sample nearest its end that refines.
  constexpr int kProbes = 48;
  std::vector<double> good;
  for (int i = 0; i <= kProbes; ++i) {
    const double t = first + (last - first) * i / kProbes;
    if ((i == 0 && first_ok) || (i == kProbes && last_ok) || (i > 0 && i < kProbes && refines_at(*part, t)))
      good.push_back(t);
  }
  if (good.empty()) return nullptr;
  const double lo = first_ok ? first : refinable_limit(*part, first, good.front());
  const double hi = last_ok ? last : refinable_limit(*part, last, good.back());
  if (!(hi > lo)) return nullptr;
  auto trimmed = std::make_shared<IntersectionCurve>(part->first_surface(), part->second_surface(),
                                                     part->to_occt(), lo, hi);
  if (!refines_at(*trimmed, lo) || !refines_at(*trimmed, hi)) return nullptr;
  return trimmed;
}

BBox IntersectionCurve::bbox() const {
  Bnd_Box box;
  BndLib_Add3dCurve::AddOptimal(GeomAdaptor_Curve(seed_, first_, last_), 0.0, box);
  return to_bbox(box);
}

}  // namespace c3d
