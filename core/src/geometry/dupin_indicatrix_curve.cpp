#include "c3d/core/dupin_indicatrix_curve.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Geom_Ellipse.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <gp_Ax2.hxx>

#include "canonical.h"
#include "geometry/occt_convert.h"

namespace c3d {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}

DupinIndicatrixCurve::DupinIndicatrixCurve(const DupinIndicatrix& d)
    : origin_(d.curvatures.point), normal_(d.curvatures.normal),
      classification_(d.curvatures.classification) {
  const PrincipalCurvatures& pc = d.curvatures;
  const Vec3 &d1 = pc.dir1, &d2 = pc.dir2;
  const double c = d.scale;
  if (classification_ == "elliptic" || classification_ == "umbilic") {
    branches_.push_back({Shape::Ellipse, d1, d2, c / std::sqrt(std::abs(pc.k1)),
                         c / std::sqrt(std::abs(pc.k2)), 0, kTwoPi});
  } else if (classification_ == "hyperbolic") {
    // k1 x^2 + k2 y^2 = 1 opens along dir1, = -1 along dir2 (k1 > 0 > k2).
    const double a = c / std::sqrt(pc.k1), b = c / std::sqrt(-pc.k2);
    const double s = std::acosh(kIndicatrixReach);
    branches_.push_back({Shape::Hyperbola, d1, d2, a, b, -s, s});
    branches_.push_back({Shape::Hyperbola, -d1, -d2, a, b, -s, s});
    branches_.push_back({Shape::Hyperbola, d2, d1, b, a, -s, s});
    branches_.push_back({Shape::Hyperbola, -d2, -d1, b, a, -s, s});
  } else {  // parabolic: k x^2 = +-1 along the curved direction, only one sign has points
    const bool first_curved = std::abs(pc.k1) >= std::abs(pc.k2);
    const Vec3& curved = first_curved ? d1 : d2;
    const Vec3& flat = first_curved ? d2 : d1;
    const double a = c / std::sqrt(std::abs(first_curved ? pc.k1 : pc.k2));
    const double l = kIndicatrixReach * a;
    branches_.push_back({Shape::Line, curved, flat, a, 1, -l, l});
    branches_.push_back({Shape::Line, -curved, -flat, a, 1, -l, l});
  }
}

CurveJet DupinIndicatrixCurve::branch_jet(const Branch& b, double s) const {
  // Coefficients of ex and ey in the position and its s-derivatives.
  double a[4] = {}, e[4] = {};
  switch (b.shape) {
    case Shape::Ellipse: {
      const double cs = std::cos(s), sn = std::sin(s);
      a[0] = b.A * cs, a[1] = -b.A * sn, a[2] = -b.A * cs, a[3] = b.A * sn;
      e[0] = b.B * sn, e[1] = b.B * cs, e[2] = -b.B * sn, e[3] = -b.B * cs;
      break;
    }
    case Shape::Hyperbola: {
      const double ch = std::cosh(s), sh = std::sinh(s);
      a[0] = b.A * ch, a[1] = b.A * sh, a[2] = b.A * ch, a[3] = b.A * sh;
      e[0] = b.B * sh, e[1] = b.B * ch, e[2] = b.B * sh, e[3] = b.B * ch;
      break;
    }
    case Shape::Line:
      a[0] = b.A, a[1] = a[2] = a[3] = 0;
      e[0] = s, e[1] = 1, e[2] = e[3] = 0;
      break;
  }
  return CurveJet{origin_ + a[0] * b.ex + e[0] * b.ey, a[1] * b.ex + e[1] * b.ey,
                  a[2] * b.ex + e[2] * b.ey, a[3] * b.ex + e[3] * b.ey};
}

CurveJet DupinIndicatrixCurve::jet(double t) const {
  const int n = branch_count();
  const int i = std::clamp(static_cast<int>(std::floor(t)), 0, n - 1);
  const Branch& b = branches_[i];
  const double w = b.s1 - b.s0;  // ds/dt
  CurveJet j = branch_jet(b, b.s0 + w * (t - i));
  j.d1 *= w;
  j.d2 *= w * w;
  j.d3 *= w * w * w;
  return j;
}

std::vector<double> DupinIndicatrixCurve::breakpoints() const {
  std::vector<double> out;
  for (int i = 1; i < branch_count(); ++i) out.push_back(i);
  return out;
}

double DupinIndicatrixCurve::nearest_parameter(const Vec3& q) const {
  constexpr int kSamples = 64;
  double best_t = 0, best_d = std::numeric_limits<double>::infinity();
  int best_branch = 0;
  for (int i = 0; i < branch_count(); ++i)
    for (int k = 0; k <= kSamples; ++k) {
      const double t = i + static_cast<double>(k) / kSamples;
      const double d = (jet(std::min(t, i + 1.0 - 1e-15)).p - q).squaredNorm();
      if (d < best_d) best_d = d, best_t = t, best_branch = i;
    }
  // Newton on (x(t) - q) . x'(t) = 0, kept inside the branch (wrapped on the ellipse).
  const double lo = best_branch, hi = best_branch + 1.0, step = 1.0 / kSamples;
  double t = std::clamp(best_t, lo, hi);
  for (int it = 0; it < 40; ++it) {
    const CurveJet j = jet(std::min(t, hi - 1e-15));
    const Vec3 r = j.p - q;
    const double f = r.dot(j.d1), df = j.d1.squaredNorm() + r.dot(j.d2);
    if (!(df > 0)) break;
    double next = t + std::clamp(-f / df, -step, step);
    next = is_periodic() ? next - std::floor(next) : std::clamp(next, lo, hi);
    const bool converged = std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t));
    t = next;
    if (converged) break;
  }
  // The end of a branch before the last is the next branch's start: stay on this one.
  if (!is_periodic() && t >= hi && hi < branch_count()) t = std::nextafter(hi, lo);
  return t;
}

BBox DupinIndicatrixCurve::bbox() const {
  constexpr int kSamples = 128;
  BBox box;
  for (int i = 0; i < branch_count(); ++i) {
    const Branch& b = branches_[i];
    for (int k = 0; k <= kSamples; ++k) box.add(branch_jet(b, b.s0 + (b.s1 - b.s0) * k / kSamples).p);
  }
  return box;
}

opencascade::handle<Geom_Curve> DupinIndicatrixCurve::branch_occt(int i) const {
  const Branch& b = branches_.at(static_cast<std::size_t>(i));
  switch (b.shape) {
    case Shape::Ellipse: {
      // OpenCASCADE wants the major axis first.
      const bool a_major = b.A >= b.B;
      const gp_Ax2 ax(to_gp_pnt(origin_), to_gp_dir(normal_), to_gp_dir(a_major ? b.ex : b.ey));
      return new Geom_Ellipse(ax, std::max(b.A, b.B), std::min(b.A, b.B));
    }
    case Shape::Hyperbola: {
      // Geom_Hyperbola: O + A cosh s X + B sinh s (N x X); ey is +-(N x X),
      // and the range is symmetric, so the trimmed point set is the same.
      const gp_Ax2 ax(to_gp_pnt(origin_), to_gp_dir(normal_), to_gp_dir(b.ex));
      return new Geom_TrimmedCurve(new Geom_Hyperbola(ax, b.A, b.B), b.s0, b.s1);
    }
    case Shape::Line:
      return new Geom_TrimmedCurve(new Geom_Line(to_gp_pnt(origin_ + b.A * b.ex), to_gp_dir(b.ey)),
                                   b.s0, b.s1);
  }
  return {};
}

void DupinIndicatrixCurve::append_canonical(std::string& out) const {
  out += "dupin_indicatrix ";
  canonical::append(out, origin_);
  canonical::append(out, normal_);
  for (const Branch& b : branches_) {
    canonical::append(out, static_cast<int64_t>(b.shape));
    canonical::append(out, b.ex);
    canonical::append(out, b.ey);
    for (double x : {b.A, b.B, b.s0, b.s1}) canonical::append(out, x);
  }
}

}  // namespace c3d
