#include "c3d/core/intersection_jet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>

#include <Eigen/Dense>

#include "c3d/core/errors.h"

namespace c3d {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Row4 = Eigen::RowVector4d;

constexpr double kTouchTolerance = 1e-10;       // sine of the angle between the normals
// Newton converges to a tangential contact only linearly and stops within
// about sqrt(1e-15) of it, where the normals still make an angle of ~1e-8
// (times the square root of the curvature difference): a refined point at a
// smaller angle than this cannot be told from a tangency.
constexpr double kRefineTouchTolerance = 1e-7;
constexpr double kSingularTolerance = 1e-12;    // sine of the angle between x_u and x_v
constexpr double kSeedAngleTolerance = 1e-10;   // |cos| of seed tangent vs curve tangent
constexpr double kJetConditionTolerance = 1e-13;     // reciprocal condition of the scaled A
constexpr double kNewtonConditionTolerance = 1e-14;  // same, during Newton
constexpr double kConvergedTolerance = 1e-15;   // residual / step relative to the size
constexpr double kAcceptTolerance = 1e-12;      // final residual relative to the size
constexpr double kGapTolerance = 1e-6;          // precondition of the jet
constexpr int kMaxIterations = 50;
constexpr int kMaxHalvings = 30;

// ---------------------------------------------------------------------------
// Linear algebra

/// Solves A x = r for a 4x4 A whose columns are scaled to unit norm first (so
/// the conditioning does not depend on how fast each parameter moves), by a
/// singular value decomposition, with one step of iterative refinement.
class ScaledSolver {
 public:
  explicit ScaledSolver(const Mat4& a) : a_(a) {
    for (int c = 0; c < 4; ++c) {
      const double n = a.col(c).norm();
      scale_[c] = n > 0.0 ? 1.0 / n : 1.0;
    }
    svd_.compute(a * scale_.asDiagonal());
    const auto& sv = svd_.singularValues();
    rcond_ = sv(0) > 0.0 && std::isfinite(sv(0)) ? sv(3) / sv(0) : 0.0;
  }
  /// sigma_min / sigma_max of the column-scaled matrix.
  double rcond() const { return rcond_; }
  Vec4 solve(const Vec4& r) const {
    Vec4 x = scale_.asDiagonal() * svd_.solve(r);
    const Vec4 residual = r - a_ * x;
    x += scale_.asDiagonal() * svd_.solve(residual);
    return x;
  }

 private:
  Mat4 a_;
  Vec4 scale_;
  Eigen::JacobiSVD<Mat4> svd_{Mat4::Identity(), Eigen::ComputeFullU | Eigen::ComputeFullV};
  double rcond_ = 0.0;
};

// ---------------------------------------------------------------------------
// Surface jets along a curve a(t) in the parameter plane

bool all_finite(const SurfaceJet& j) {
  return is_finite(j.p) && is_finite(j.du) && is_finite(j.dv) && is_finite(j.duu) &&
         is_finite(j.duv) && is_finite(j.dvv) && is_finite(j.duuu) && is_finite(j.duuv) &&
         is_finite(j.duvv) && is_finite(j.dvvv);
}

/// S_i a_i
Vec3 first_order(const SurfaceJet& j, const Vec2& a) { return j.du * a[0] + j.dv * a[1]; }

/// S_ij a_i b_j
Vec3 second_order(const SurfaceJet& j, const Vec2& a, const Vec2& b) {
  return j.duu * (a[0] * b[0]) + j.duv * (a[0] * b[1] + a[1] * b[0]) + j.dvv * (a[1] * b[1]);
}

/// S_ijk a_i a_j a_k
Vec3 third_order(const SurfaceJet& j, const Vec2& a) {
  const double u = a[0], v = a[1];
  return j.duuu * (u * u * u) + j.duuv * (3.0 * u * u * v) + j.duvv * (3.0 * u * v * v) +
         j.dvvv * (v * v * v);
}

/// The part of d^k/dt^k S(a(t)) that does not contain a^(k) (Faa di Bruno):
/// k = 1: 0; k = 2: S_ij a_i' a_j'; k = 3: S_ijk a_i' a_j' a_k' + 3 S_ij a_i'' a_j'.
Vec3 lower_order_terms(const SurfaceJet& j, const std::array<Vec2, 4>& a, std::size_t k) {
  switch (k) {
    case 2:
      return second_order(j, a[1], a[1]);
    case 3:
      return third_order(j, a[1]) + 3.0 * second_order(j, a[2], a[1]);
    default:
      return Vec3::Zero();
  }
}

/// Unit normal, or zero at a singular point.
Vec3 unit_normal_or_zero(const SurfaceJet& j) {
  const Vec3 m = j.du.cross(j.dv);
  const double n = m.norm();
  if (!(n > kSingularTolerance * j.du.norm() * j.dv.norm()) || !is_finite(m)) return Vec3::Zero();
  return m / n;
}

/// d N / d(u or v) of the unit normal N = m/|m|, m = x_u x x_v, given dm.
Vec3 unit_normal_derivative(const Vec3& n, double m_norm, const Vec3& dm) {
  return (dm - n * n.dot(dm)) / m_norm;
}

/// A length characteristic of the model at the point (metres): the size of
/// the coordinates and of the parameter derivatives. Relative tolerances are
/// relative to it.
double local_size(const SurfaceJet& j1, const SurfaceJet& j2) {
  return std::max({j1.p.norm(), j2.p.norm(), j1.du.norm(), j1.dv.norm(), j2.du.norm(),
                   j2.dv.norm(), 1e-300});
}

// ---------------------------------------------------------------------------
// Newton's method on the four equations

/// Fourth equation: value (metres) and gradient with respect to
/// (u1, v1, u2, v2); false where it is degenerate.
using FourthEquation =
    std::function<bool(const SurfaceJet& j1, const SurfaceJet& j2, double& value, Row4& gradient)>;

struct Evaluation {
  IntersectionParameters x;
  SurfaceJet j1, j2;
  Vec4 f = Vec4::Zero();
  Mat4 jacobian = Mat4::Zero();
  double sin_angle = 0.0;  // between the normals
  double size = 1.0;
  bool ok = false;
};

double wrap_or_clamp(double t, double lo, double hi, bool periodic, bool unbounded) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return t;
  if (periodic) {
    const double period = hi - lo;
    double r = std::fmod(t - lo, period);
    if (r < 0.0) r += period;
    return lo + r;
  }
  if (unbounded) return t;
  return std::clamp(t, lo, hi);
}

Vec2 keep_in_domain(const SurfaceGeometry& s, const Vec2& uv) {
  const ParameterBounds b = s.bounds();
  const bool unbounded = s.is_unbounded();
  return Vec2(wrap_or_clamp(uv[0], b.u0, b.u1, s.is_u_periodic(), unbounded),
              wrap_or_clamp(uv[1], b.v0, b.v1, s.is_v_periodic(), unbounded));
}

Evaluation evaluate(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                    const IntersectionParameters& x, const FourthEquation& fourth) {
  Evaluation e;
  e.x = x;
  try {
    e.j1 = s1.jet(x.uv1[0], x.uv1[1]);
    e.j2 = s2.jet(x.uv2[0], x.uv2[1]);
  } catch (const Error&) {
    return e;
  }
  if (!all_finite(e.j1) || !all_finite(e.j2)) return e;
  e.size = local_size(e.j1, e.j2);
  const Vec3 n1 = unit_normal_or_zero(e.j1);
  const Vec3 n2 = unit_normal_or_zero(e.j2);
  e.sin_angle = n1.cross(n2).norm();
  e.f.head<3>() = e.j1.p - e.j2.p;
  e.jacobian.block<3, 1>(0, 0) = e.j1.du;
  e.jacobian.block<3, 1>(0, 1) = e.j1.dv;
  e.jacobian.block<3, 1>(0, 2) = -e.j2.du;
  e.jacobian.block<3, 1>(0, 3) = -e.j2.dv;
  double g = 0.0;
  Row4 grad = Row4::Zero();
  if (!fourth(e.j1, e.j2, g, grad)) return e;
  e.f[3] = g;
  e.jacobian.row(3) = grad;
  e.ok = e.f.allFinite() && e.jacobian.allFinite();
  return e;
}

/// World-space length of a parameter step on both surfaces.
double world_step(const Evaluation& e, const Vec4& delta) {
  return (e.j1.du * delta[0] + e.j1.dv * delta[1]).norm() +
         (e.j2.du * delta[2] + e.j2.dv * delta[3]).norm();
}

std::optional<IntersectionParameters> newton(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                                             IntersectionParameters guess,
                                             const FourthEquation& fourth) {
  if (!guess.uv1.allFinite() || !guess.uv2.allFinite()) return std::nullopt;
  guess.uv1 = keep_in_domain(s1, guess.uv1);
  guess.uv2 = keep_in_domain(s2, guess.uv2);
  Evaluation cur = evaluate(s1, s2, guess, fourth);
  if (!cur.ok) return std::nullopt;
  for (int it = 0; it < kMaxIterations; ++it) {
    const double fn = cur.f.norm();
    if (fn <= kConvergedTolerance * cur.size) break;
    const ScaledSolver solver(cur.jacobian);
    if (!(solver.rcond() > kNewtonConditionTolerance)) return std::nullopt;
    const Vec4 delta = -solver.solve(cur.f);
    if (!delta.allFinite()) return std::nullopt;
    // Halving line search on |f| (all four equations are in metres).
    double lambda = 1.0;
    bool accepted = false;
    Evaluation trial;
    for (int h = 0; h < kMaxHalvings; ++h) {
      IntersectionParameters x;
      x.uv1 = keep_in_domain(s1, cur.x.uv1 + lambda * delta.head<2>());
      x.uv2 = keep_in_domain(s2, cur.x.uv2 + lambda * delta.tail<2>());
      trial = evaluate(s1, s2, x, fourth);
      accepted = trial.ok && trial.f.norm() < fn;
      if (accepted) break;
      lambda *= 0.5;
    }
    if (!accepted) break;  // at the rounding floor (or stuck: judged below)
    const double step = world_step(cur, lambda * delta);
    cur = trial;
    if (step <= kConvergedTolerance * cur.size) break;
  }
  if (!(cur.f.norm() <= kAcceptTolerance * cur.size)) return std::nullopt;
  if (!(cur.sin_angle > kRefineTouchTolerance)) return std::nullopt;
  // The fourth equation must pick out the point (not hold along the curve).
  if (!(ScaledSolver(cur.jacobian).rcond() > kNewtonConditionTolerance)) return std::nullopt;
  return cur.x;
}

// ---------------------------------------------------------------------------
// The jet

[[noreturn]] void throw_touch() {
  throw Undefined("the two surfaces touch here (parallel normals), so their intersection is not a "
                  "regular curve at this point and its tangent is not defined");
}

CurveJet jet_from(const SurfaceJet& j1, const SurfaceJet& j2, const SeedJet& seed) {
  if (!all_finite(j1) || !all_finite(j2)) {
    throw Undefined("a surface's derivatives are not finite at the intersection point, so the "
                    "intersection curve's derivatives are not defined");
  }
  if (!is_finite(seed.p) || !is_finite(seed.d1) || !is_finite(seed.d2) || !is_finite(seed.d3) ||
      !is_finite(seed.d4)) {
    throw Undefined("the seed curve's derivatives are not finite here, so it defines no normal "
                    "plane");
  }
  const Vec3 n1 = unit_normal_or_zero(j1);
  const Vec3 n2 = unit_normal_or_zero(j2);
  if (n1.isZero(0.0)) {
    throw Undefined("the first surface is singular at the intersection point (x_u and x_v are "
                    "parallel or zero), so the intersection curve's derivatives are not defined");
  }
  if (n2.isZero(0.0)) {
    throw Undefined("the second surface is singular at the intersection point (x_u and x_v are "
                    "parallel or zero), so the intersection curve's derivatives are not defined");
  }
  const Vec3 tangent = n1.cross(n2);
  const double sin_angle = tangent.norm();
  if (!(sin_angle > kTouchTolerance)) throw_touch();
  const double c1_norm = seed.d1.norm();
  if (!(c1_norm > 0.0)) {
    throw Undefined("the seed curve has no tangent here (zero derivative), so it defines no normal "
                    "plane to pick the point of the intersection curve");
  }
  const Vec3 c1_unit = seed.d1 / c1_norm;

  // Preconditions: a common point, in the seed's normal plane.
  const double size = std::max(local_size(j1, j2), (j1.p - seed.p).norm());
  const double gap = (j1.p - j2.p).norm();
  const double off_plane = std::abs((j1.p - seed.p).dot(c1_unit));
  if (gap > kGapTolerance * size || off_plane > kGapTolerance * size) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the given parameters are not a point of the intersection curve in the seed's "
                  "normal plane (gap between the surfaces %.3g m, distance from the plane %.3g m)",
                  gap, off_plane);
    throw InputRejected(buf);
  }
  if (!(std::abs(c1_unit.dot(tangent / sin_angle)) > kSeedAngleTolerance)) {
    throw Undefined("the seed curve crosses the intersection curve at a right angle here, so its "
                    "normal plane contains the curve's tangent and picks no single point");
  }

  Mat4 a;
  a.block<3, 1>(0, 0) = j1.du;
  a.block<3, 1>(0, 1) = j1.dv;
  a.block<3, 1>(0, 2) = -j2.du;
  a.block<3, 1>(0, 3) = -j2.dv;
  // Fourth row divided by |c'| so that it is in the same units as the others.
  a.row(3) << c1_unit.dot(j1.du), c1_unit.dot(j1.dv), 0.0, 0.0;
  const ScaledSolver solver(a);
  if (!(solver.rcond() > kJetConditionTolerance)) throw_touch();

  const std::array<Vec3, 5> c = {seed.p, seed.d1, seed.d2, seed.d3, seed.d4};
  static constexpr double kBinomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  std::array<Vec3, 4> x;  // x^(k)
  std::array<Vec2, 4> da, db;  // k-th derivatives of (u1, v1) and (u2, v2)
  x[0] = j1.p;
  da[0] = Vec2::Zero();
  db[0] = Vec2::Zero();
  for (std::size_t k = 1; k <= 3; ++k) {
    const Vec3 r1 = lower_order_terms(j1, da, k);
    const Vec3 r2 = lower_order_terms(j2, db, k);
    // h^(k) = sum_j binom(k, j) (x - c)^(k-j) . c^(j+1) = 0; the j = 0 term holds
    // the unknown S1_i a_i^(k) . c'.
    double known = (r1 - c[k]).dot(c[1]);
    for (std::size_t j = 1; j <= k; ++j) known += kBinomial[k][j] * (x[k - j] - c[k - j]).dot(c[j + 1]);
    Vec4 rhs;
    rhs.head<3>() = r2 - r1;
    rhs[3] = -known / c1_norm;
    const Vec4 q = solver.solve(rhs);
    da[k] = q.head<2>();
    db[k] = q.tail<2>();
    x[k] = first_order(j1, da[k]) + r1;
  }
  CurveJet out{x[0], x[1], x[2], x[3]};
  if (!is_finite(out.d1) || !is_finite(out.d2) || !is_finite(out.d3)) throw_touch();
  return out;
}

}  // namespace

std::optional<IntersectionParameters> refine_intersection_nearest(const SurfaceGeometry& s1,
                                                                  const SurfaceGeometry& s2,
                                                                  const Vec3& q,
                                                                  IntersectionParameters guess) {
  if (!is_finite(q)) return std::nullopt;
  // g = (S1 - q) . T, T = N1 x N2 / |N1 x N2| (unit normals), with its exact
  // gradient (T moves with both surfaces' second derivatives).
  const FourthEquation fourth = [&q](const SurfaceJet& j1, const SurfaceJet& j2, double& value,
                                     Row4& gradient) {
    const Vec3 m1 = j1.du.cross(j1.dv);
    const Vec3 m2 = j2.du.cross(j2.dv);
    const double m1n = m1.norm(), m2n = m2.norm();
    if (!(m1n > kSingularTolerance * j1.du.norm() * j1.dv.norm()) ||
        !(m2n > kSingularTolerance * j2.du.norm() * j2.dv.norm())) {
      return false;
    }
    const Vec3 n1 = m1 / m1n, n2 = m2 / m2n;
    const Vec3 t = n1.cross(n2);
    const double tn = t.norm();
    if (!(tn > kTouchTolerance)) return false;
    const Vec3 t_unit = t / tn;
    const Vec3 dn1_u = unit_normal_derivative(n1, m1n, j1.duu.cross(j1.dv) + j1.du.cross(j1.duv));
    const Vec3 dn1_v = unit_normal_derivative(n1, m1n, j1.duv.cross(j1.dv) + j1.du.cross(j1.dvv));
    const Vec3 dn2_u = unit_normal_derivative(n2, m2n, j2.duu.cross(j2.dv) + j2.du.cross(j2.duv));
    const Vec3 dn2_v = unit_normal_derivative(n2, m2n, j2.duv.cross(j2.dv) + j2.du.cross(j2.dvv));
    const std::array<Vec3, 4> dt = {dn1_u.cross(n2), dn1_v.cross(n2), n1.cross(dn2_u),
                                    n1.cross(dn2_v)};
    const Vec3 r = j1.p - q;
    value = r.dot(t_unit);
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec3 dt_unit = (dt[i] - t_unit * t_unit.dot(dt[i])) / tn;
      gradient[static_cast<Eigen::Index>(i)] = r.dot(dt_unit);
    }
    gradient[0] += j1.du.dot(t_unit);
    gradient[1] += j1.dv.dot(t_unit);
    return true;
  };
  return newton(s1, s2, guess, fourth);
}

std::optional<IntersectionParameters> refine_intersection_in_plane(const SurfaceGeometry& s1,
                                                                   const SurfaceGeometry& s2,
                                                                   const Vec3& plane_point,
                                                                   const Vec3& plane_normal,
                                                                   IntersectionParameters guess) {
  const double nn = plane_normal.norm();
  if (!is_finite(plane_normal) || !(nn > 0.0)) {
    throw InputRejected("the plane's normal is zero (or not finite), so it defines no plane");
  }
  if (!is_finite(plane_point)) return std::nullopt;
  const Vec3 n = plane_normal / nn;
  const FourthEquation fourth = [&](const SurfaceJet& j1, const SurfaceJet&, double& value,
                                    Row4& gradient) {
    value = (j1.p - plane_point).dot(n);
    gradient << n.dot(j1.du), n.dot(j1.dv), 0.0, 0.0;
    return true;
  };
  return newton(s1, s2, guess, fourth);
}

CurveJet compute_intersection_jet(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                                  const IntersectionParameters& at, const SeedJet& seed) {
  return jet_from(s1.jet(at.uv1[0], at.uv1[1]), s2.jet(at.uv2[0], at.uv2[1]), seed);
}

CurveJet compute_intersection_jet(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                                  const IntersectionParameters& at, const Vec3& tangent_hint) {
  const SurfaceJet j1 = s1.jet(at.uv1[0], at.uv1[1]);
  const SurfaceJet j2 = s2.jet(at.uv2[0], at.uv2[1]);
  const Vec3 t = unit_normal_or_zero(j1).cross(unit_normal_or_zero(j2));
  const double tn = t.norm();
  if (!(tn > kTouchTolerance)) {
    // jet_from says which: a singular surface or touching surfaces.
    return jet_from(j1, j2, SeedJet{j1.p, Vec3::UnitX(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  }
  Vec3 direction = t / tn;
  if (is_finite(tangent_hint) && direction.dot(tangent_hint) < 0.0) direction = -direction;
  return jet_from(j1, j2, SeedJet{j1.p, direction, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
}

}  // namespace c3d
