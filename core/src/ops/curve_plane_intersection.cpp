#include "ops/curve_plane_intersection.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "c3d/core/curve_geometry.h"

namespace c3d::ops {

namespace {

struct SignedDistance {
  const CurveGeometry& curve;
  const PlaneValue& plane;
  double f(double t) const { return plane.normal.dot(curve.point(t) - plane.point); }
  /// f and its first two derivatives at t.
  std::array<double, 3> jet(double t) const {
    const CurveJet j = curve.jet(t);
    return {plane.normal.dot(j.p - plane.point), plane.normal.dot(j.d1), plane.normal.dot(j.d2)};
  }
};

/// Root of g in [a, b] where g(a) and g(b) differ in sign: Newton steps on
/// g with derivative dg, replaced by bisection whenever they leave the bracket.
template <class G>
double bracketed_root(const G& g_and_dg, double a, double b, double ga) {
  double t = 0.5 * (a + b);
  for (int it = 0; it < 100; ++it) {
    const auto [g, dg] = g_and_dg(t);
    if (g == 0) return t;
    if ((g < 0) == (ga < 0)) a = t, ga = g;
    else b = t;
    double next = dg != 0 ? t - g / dg : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - t) <= 1e-16 * std::max(1.0, std::abs(t)) || b - a <= 1e-16 * std::max(1.0, std::abs(t)))
      return next;
    t = next;
  }
  return t;
}

/// Newton on g from t, each step kept within [lo, hi]; t itself when a step
/// would not bring g closer to zero.
template <class G>
double polished_root(const G& g_and_dg, double t, double lo, double hi) {
  auto [g, dg] = g_and_dg(t);
  for (int it = 0; it < 20 && g != 0 && dg != 0; ++it) {
    const double next = std::clamp(t - g / dg, lo, hi);
    const auto [gn, dgn] = g_and_dg(next);
    if (!(std::abs(gn) < std::abs(g))) break;
    t = next, g = gn, dg = dgn;
  }
  return t;
}

/// Sample parameters: each span between breakpoints gets the curve's search
/// density, so that two roots rarely share one sample interval.
std::vector<double> sample_parameters(const CurveGeometry& c) {
  std::vector<double> ends{c.first_parameter()};
  for (double b : c.breakpoints())
    if (b > ends.back() && b < c.last_parameter()) ends.push_back(b);
  ends.push_back(c.last_parameter());
  const int n = std::max(16, c.search_samples());
  std::vector<double> ts;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k)
    for (int i = 0; i < n; ++i) ts.push_back(ends[k] + (ends[k + 1] - ends[k]) * i / n);
  ts.push_back(c.last_parameter());
  return ts;
}

}  // namespace

std::optional<std::vector<Value>> intersect_curve_plane(const Value& curve, const PlaneValue& plane) {
  const CurvePtr c = as_curve(curve);
  if (!c || c->is_unbounded()) return std::nullopt;
  const SignedDistance d{*c, plane};
  const std::vector<double> ts = sample_parameters(*c);
  std::vector<std::array<double, 3>> js;
  js.reserve(ts.size());
  for (double t : ts) js.push_back(d.jet(t));
  const double size = std::max(1.0, c->cached_bbox().diagonal());
  const double tol = 1e-12 * std::max(size, plane.point.norm());
  if (std::all_of(js.begin(), js.end(), [&](const auto& j) { return std::abs(j[0]) <= tol; }))
    return std::vector<Value>{curve};

  std::vector<double> roots;
  auto f_df = [&](double t) {
    const auto j = d.jet(t);
    return std::pair{j[0], j[1]};
  };
  auto df_ddf = [&](double t) {
    const auto j = d.jet(t);
    return std::pair{j[1], j[2]};
  };
  const auto near_zero = [&](double f) { return std::abs(f) <= tol; };
  for (std::size_t i = 0; i < ts.size(); ++i) {
    // A sample on the plane (an end of the curve on it, a root that rounding
    // puts on either side): Newton from it, kept to its neighbours.
    if (near_zero(js[i][0]))
      roots.push_back(polished_root(f_df, ts[i], ts[i == 0 ? 0 : i - 1], ts[i + 1 == ts.size() ? i : i + 1]));
    if (i + 1 == ts.size()) break;
    const double fa = js[i][0], fb = js[i + 1][0];
    if (!near_zero(fa) && !near_zero(fb) && (fa < 0) != (fb < 0)) {
      roots.push_back(bracketed_root(f_df, ts[i], ts[i + 1], fa));
    } else if ((js[i][1] < 0) != (js[i + 1][1] < 0) && js[i][1] != 0 && js[i + 1][1] != 0) {
      // |f| has an extremum inside: a touching point if f vanishes there.
      const double t = bracketed_root(df_ddf, ts[i], ts[i + 1], js[i][1]);
      if (std::abs(d.f(t)) <= tol) roots.push_back(t);
    }
  }
  std::vector<Value> parts;
  for (double t : roots) {
    const Vec3 p = c->point(t);
    const bool duplicate = std::any_of(parts.begin(), parts.end(), [&](const Value& v) {
      return (std::get<PointValue>(v).point - p).norm() < 1e-9 * std::max(1.0, p.norm());
    });
    if (!duplicate) parts.push_back(PointValue{p});
  }
  return parts;
}

}  // namespace c3d::ops
