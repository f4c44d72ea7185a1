#include "geometry/locus_surface.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"

namespace c3d {

Vec3 point_at_fraction(const CurveGeometry& c, double u) {
  return c.point(c.first_parameter() + u * (c.last_parameter() - c.first_parameter()));
}

LocusSurface::LocusSurface(std::vector<ops::SampledPiece<CurvePtr>> pieces, bool v_periodic)
    : pieces_(std::move(pieces)), u_periodic_(true), v_periodic_(v_periodic) {
  if (pieces_.empty()) throw Error("internal: a locus surface needs at least one piece");
  for (const auto& p : pieces_)
    for (const auto& c : p.nodes) u_periodic_ = u_periodic_ && c->is_periodic();
}

ParameterBounds LocusSurface::bounds() const {
  return {0.0, 1.0, pieces_.front().a, pieces_.back().b};
}

int LocusSurface::approximation_columns() const {
  return std::max(24, 4 * static_cast<int>(pieces_.size()));
}

SurfaceJet LocusSurface::jet(double u, double v) const {
  const Vec2 uv = normalize_uv(Vec2(u, v));
  u = uv.x(), v = uv.y();
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), v,
                             [](double x, const ops::SampledPiece<CurvePtr>& p) { return x < p.b; });
  if (it == pieces_.end()) --it;
  const auto w = lobatto_weights(it->a, it->b, v);
  SurfaceJet s{};
  for (Vec3* x : {&s.p, &s.du, &s.dv, &s.duu, &s.duv, &s.dvv, &s.duuu, &s.duuv, &s.duvv, &s.dvvv})
    x->setZero();
  for (int k = 0; k < kLobattoNodes; ++k) {
    const CurveGeometry& c = *it->nodes[k];
    const double t0 = c.first_parameter(), L = c.last_parameter() - t0;
    const CurveJet j = c.jet(t0 + u * L);
    const Vec3 d1 = j.d1 * L, d2 = j.d2 * (L * L), d3 = j.d3 * (L * L * L);
    s.p += w[0][k] * j.p;
    s.du += w[0][k] * d1;
    s.duu += w[0][k] * d2;
    s.duuu += w[0][k] * d3;
    s.dv += w[1][k] * j.p;
    s.duv += w[1][k] * d1;
    s.duuv += w[1][k] * d2;
    s.dvv += w[2][k] * j.p;
    s.duvv += w[2][k] * d1;
    s.dvvv += w[3][k] * j.p;
  }
  return s;
}

}  // namespace c3d
