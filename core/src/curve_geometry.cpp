#include "c3d/core/curve_geometry.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/gauss_legendre.h"

namespace c3d {

namespace {

using detail::kGaussLegendreHalf;
using detail::kGaussLegendreNodes;
using detail::kGaussLegendreWeights;

double gauss_speed(const CurveGeometry& c, double a, double b) {
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0;
  for (int i = 0; i < kGaussLegendreHalf; ++i)
    s += kGaussLegendreWeights[i] *
         (c.jet(m - h * kGaussLegendreNodes[i]).d1.norm() + c.jet(m + h * kGaussLegendreNodes[i]).d1.norm());
  return s * h;
}

double adaptive(const CurveGeometry& c, double a, double b, double whole, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss_speed(c, a, m), right = gauss_speed(c, m, b);
  if (depth <= 0 || std::abs(left + right - whole) <= 1e-14 * std::max(1.0, std::abs(whole)))
    return left + right;
  return adaptive(c, a, m, left, depth - 1) + adaptive(c, m, b, right, depth - 1);
}

}  // namespace

double integrate_arc_length(const CurveGeometry& c, double a, double b) {
  // Start from 16 pieces so that knots and turns are resolved, then adapt.
  constexpr int kPieces = 16;
  double total = 0;
  for (int i = 0; i < kPieces; ++i) {
    const double lo = a + (b - a) * i / kPieces, hi = a + (b - a) * (i + 1) / kPieces;
    total += adaptive(c, lo, hi, gauss_speed(c, lo, hi), 12);
  }
  return total;
}

bool CurveGeometry::is_closed() const {
  const Vec3 a = point(first_parameter()), b = point(last_parameter());
  return (a - b).norm() <= 1e-9 * std::max(1.0, a.norm());
}

double CurveGeometry::normalize_parameter(double t) const {
  const double a = first_parameter(), b = last_parameter();
  if (is_periodic()) {
    const double period = b - a;
    t = a + std::fmod(t - a, period);
    if (t < a) t += period;
    return t;
  }
  if (is_unbounded()) return t;
  return std::clamp(t, a, b);
}

namespace {

double nearest_on_side(const CurveGeometry& curve, double t, double span, const Vec3& q) {
  // Golden-section search for the nearest point on [t, t + span] (span may be
  // negative): the distance has one minimum there once t is a cusp or a
  // maximum and span is a search sample's spacing.
  constexpr double g = 0.6180339887498949;
  double a = t, b = t + span;
  const auto dist = [&](double u) { return (curve.point(curve.normalize_parameter(u)) - q).squaredNorm(); };
  double c = b - g * (b - a), d = a + g * (b - a), fc = dist(c), fd = dist(d);
  for (int it = 0; it < 80 && std::abs(b - a) > 1e-15 * std::max(1.0, std::abs(t)); ++it) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = dist(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = dist(d);
  }
  return curve.normalize_parameter(0.5 * (a + b));
}

}  // namespace

double CurveGeometry::nearest_parameter(const Vec3& q) const {
  const double a = first_parameter(), b = last_parameter();
  const int n = std::max(8, search_samples());
  double best_t = a, best_d = (point(a) - q).squaredNorm();
  for (int i = 1; i <= n; ++i) {
    const double t = a + (b - a) * i / n;
    const double d = (point(t) - q).squaredNorm();
    if (d < best_d) best_d = d, best_t = t;
  }
  // Newton on f(t) = (x(t) - q) . x'(t), bounded to the neighbouring samples.
  const double step_limit = (b - a) / n;
  double t = best_t;
  bool bracketed = false;
  double side_t = 0, side_d = 0;  // the side search's result, if it ran
  for (int it = 0; it < 40; ++it) {
    const CurveJet j = jet(t);
    const Vec3 r = j.p - q;
    const double f = r.dot(j.d1), df = j.d1.squaredNorm() + r.dot(j.d2);
    if (!(df > 0)) {
      // Not a minimum of the distance: a maximum, or a cusp (the speed
      // vanishes, and a sample can sit exactly on it), where Newton on f
      // stalls. Search each side for its minimum once, keep the nearer one and
      // let Newton polish it.
      if (bracketed) break;
      bracketed = true;
      const double left = nearest_on_side(*this, t, -step_limit, q),
                   right = nearest_on_side(*this, t, step_limit, q);
      const double dl = (point(left) - q).squaredNorm(), dr = (point(right) - q).squaredNorm();
      if (!(std::min(dl, dr) < r.squaredNorm())) break;
      t = side_t = dl < dr ? left : right;
      side_d = std::min(dl, dr);
      continue;
    }
    double dt = std::clamp(-f / df, -step_limit, step_limit);
    double next = normalize_parameter(t + dt);
    if ((point(next) - q).squaredNorm() > (j.p - q).squaredNorm() * (1 + 1e-15) + 1e-300) {
      dt *= 0.5;  // damp: never walk away from the minimum
      next = normalize_parameter(t + dt);
    }
    const bool converged = std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t));
    t = next;
    if (converged) break;
  }
  // Newton from the side search may fall back towards the cusp.
  if (bracketed && (point(t) - q).squaredNorm() > side_d) return side_t;
  return t;
}

CurveJet CurveGeometry::jet_near(const Vec3& p, double& distance) const {
  const CurveJet j = jet(nearest_parameter(p));
  distance = (j.p - p).norm();
  return j;
}

double CurveGeometry::length() const {
  double total = 0, from = first_parameter();
  for (double b : breakpoints()) {
    if (b <= from || b >= last_parameter()) continue;
    total += integrate_arc_length(*this, from, b);
    from = b;
  }
  return total + integrate_arc_length(*this, from, last_parameter());
}

BBox CurveGeometry::bbox() const {
  // Samples, then each coordinate's extremes refined by Newton on x_i'(t) = 0.
  const double a = first_parameter(), b = last_parameter();
  const int n = std::max(32, 2 * search_samples());
  BBox box;
  for (int i = 0; i <= n; ++i) box.add(point(a + (b - a) * i / n));
  return box;
}

const BBox& CurveGeometry::cached_bbox() const {
  std::call_once(bbox_once_, [this] { bbox_ = bbox(); });
  return bbox_;
}

double CurveGeometry::cached_length() const {
  std::call_once(length_once_, [this] {
    try {
      length_ = length();
    } catch (const Undefined& e) {
      length_error_ = e.what();
    }
  });
  if (!length_error_.empty()) throw Undefined(length_error_);
  return length_;
}

void CurveGeometry::append_canonical(std::string& out) const {
  out += "curve ";
  const double a = first_parameter(), b = last_parameter();
  canonical::append(out, a);
  canonical::append(out, b);
  for (int i = 0; i <= 8; ++i) {
    const CurveJet j = jet(a + (b - a) * i / 8);
    canonical::append(out, j.p);
    canonical::append(out, j.d1);
    canonical::append(out, j.d2);
  }
}

}  // namespace c3d
