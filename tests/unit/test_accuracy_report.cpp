// Measured accuracy of the differential geometry (docs/accuracy.md is filled
// from this test's output). For each reference scene of tests/reference/eval:
//  * the closed-form value, computed independently in long double (the
//    Meusnier point from its three contact equations, not from rho'/tau);
//  * ours: the scene evaluated by the kernel (exact jets);
//  * forward and central difference quotients (thesis section 4.1) of the same
//    curve's (surface's) positions, each at its best step h in 1e-1..1e-12;
//  * OpenCASCADE's own approximations where the kernel has one: the helix as
//    GeomAPI_PointsToBSpline through exact points at 1e-7 (HelixCurve::to_occt)
//    and the two-cylinder curve as BRepAlgoAPI_Section's approximating spline
//    (IntersectionCurve::to_occt), curvature and torsion from their D3.
// It asserts that ours is within 1e-12 (relative) on exact curves and
// surfaces and 1e-9 on the intersection curve, and that it beats every
// difference quotient and every OCCT approximation; then it prints the table.
//
// Regenerate the table:
//   cmake --build build -j2 --target c3d_unit_tests &&
//   build/bin/c3d_unit_tests --gtest_filter='AccuracyReport.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "c3d/core/curve_differential_geometry.h"
#include "c3d/core/errors.h"
#include "c3d/core/surface_differential_geometry.h"
#include "test_helpers.h"

namespace c3d::test {
namespace {

using L = long double;
using VL = Eigen::Matrix<long double, 3, 1>;
constexpr L kPiL = 3.141592653589793238462643383279502884L;

VL to_l(const Vec3& v) { return VL(v.x(), v.y(), v.z()); }
Vec3 to_d(const VL& v) {
  return Vec3(static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z()));
}

// ---- closed forms in long double ----

struct JetL {
  VL p, d1, d2, d3;
};

struct Invariants {
  double kappa = 0, tau = 0;
  std::optional<Vec3> meusnier;  // none at a planar point
  double sphere_radius = 0;
};

/// kappa = |x' x x''| / |x'|^3, tau = det / |x' x x''|^2, and the centre M of
/// the osculating sphere from |x - M|^2 stationary to third order:
///   (M - x).x' = 0, (M - x).x'' = |x'|^2, (M - x).x''' = 3 x'.x''
/// (Cramer's rule), an independent route to the Meusnier point.
Invariants reference_invariants(const JetL& j) {
  const VL c = j.d1.cross(j.d2);
  const L speed = j.d1.norm();
  const L det = c.dot(j.d3);
  Invariants out;
  out.kappa = static_cast<double>(c.norm() / (speed * speed * speed));
  out.tau = static_cast<double>(det / c.squaredNorm());
  if (det != 0) {
    const VL r = (j.d1.squaredNorm() * j.d3.cross(j.d1) + 3 * j.d1.dot(j.d2) * c) / det;
    out.meusnier = to_d(j.p + r);
    out.sphere_radius = static_cast<double>(r.norm());
  }
  return out;
}

/// The cubic Bezier of bezier_cubic.jsonl.
JetL bezier(L t) {
  const VL c0(0, 0, 0), c1(1, 1, 0), c2(2, 0, 1), c3(3, 2, 1);
  const L s = 1 - t;
  return {s * s * s * c0 + 3 * t * s * s * c1 + 3 * t * t * s * c2 + t * t * t * c3,
          3 * (s * s * (c1 - c0) + 2 * t * s * (c2 - c1) + t * t * (c3 - c2)),
          6 * (s * (c2 - 2 * c1 + c0) + t * (c3 - 2 * c2 + c1)), 6 * (c3 - 3 * c2 + 3 * c1 - c0)};
}

/// Parameter of the point of the Bezier nearest to p (Newton in long double).
L bezier_parameter(const Vec3& p, L t) {
  const VL q = to_l(p);
  for (int i = 0; i < 50; ++i) {
    const JetL j = bezier(t);
    const VL r = j.p - q;
    t -= r.dot(j.d1) / (j.d1.squaredNorm() + r.dot(j.d2));
  }
  return t;
}

/// The ellipse of ellipse_flat.jsonl: (3 cos t, 2 sin t, 0).
JetL ellipse(L t) {
  const L a = 3, b = 2, c = std::cos(t), s = std::sin(t);
  return {VL(a * c, b * s, 0), VL(-a * s, b * c, 0), VL(-a * c, -b * s, 0), VL(a * s, -b * c, 0)};
}

/// The helix of helix_right.jsonl: (2 cos t, 2 sin t, t/2).
JetL helix(L t) {
  const L r = 2, h = 0.5L, c = std::cos(t), s = std::sin(t);
  return {VL(r * c, r * s, h * t), VL(-r * s, r * c, h), VL(-r * c, -r * s, 0), VL(r * s, -r * c, 0)};
}

/// The upper branch of y^2 + z^2 = 1 and x^2 + y^2 = 1/4 (two_cylinders):
/// x = cos(t)/2, y = sin(t)/2, z = sqrt(1 - y^2), derivatives by implicit
/// differentiation of z^2 = 1 - y^2.
JetL two_cylinders(L t) {
  const L c = std::cos(t), s = std::sin(t);
  const L x = c / 2, x1 = -s / 2, x2 = -c / 2, x3 = s / 2;
  const L y = s / 2, y1 = c / 2, y2 = -s / 2, y3 = -c / 2;
  const L z = std::sqrt(1 - y * y);
  const L z1 = -y * y1 / z;
  const L z2 = -(y1 * y1 + y * y2 + z1 * z1) / z;
  const L z3 = -(3 * y1 * y2 + y * y3 + 3 * z1 * z2) / z;
  return {VL(x, y, z), VL(x1, y1, z1), VL(x2, y2, z2), VL(x3, y3, z3)};
}

// ---- difference quotients of positions ----

using Positions = std::function<Vec3(double)>;

CurveJet forward_jet(const Positions& x, double t, double h) {
  const Vec3 x0 = x(t), x1 = x(t + h), x2 = x(t + 2 * h), x3 = x(t + 3 * h);
  return {x0, (x1 - x0) / h, (x2 - 2 * x1 + x0) / (h * h), (x3 - 3 * x2 + 3 * x1 - x0) / (h * h * h)};
}

CurveJet central_jet(const Positions& x, double t, double h) {
  const Vec3 m2 = x(t - 2 * h), m1 = x(t - h), x0 = x(t), p1 = x(t + h), p2 = x(t + 2 * h);
  return {x0, (p1 - m1) / (2 * h), (p1 - 2 * x0 + m1) / (h * h),
          (p2 - 2 * p1 + 2 * m1 - m2) / (2 * h * h * h)};
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Errors of one evaluation against the reference: curvature and torsion
/// relative (torsion absolute in 1/m where the reference is 0), Meusnier point
/// relative to the sphere's radius (0 when both agree it is undefined, inf when
/// one is undefined and the other not).
struct Errors {
  double kappa = kInf, tau = kInf, meusnier = kInf;
};

Errors errors_of(const Invariants& ref, const std::function<CurveJet()>& jet) {
  Errors e;
  CurveJet j;
  try {
    j = jet();
    e.kappa = std::abs(compute_curvature(j) - ref.kappa) / ref.kappa;
    const double tau = compute_torsion(j);
    e.tau = ref.tau != 0 ? std::abs(tau - ref.tau) / std::abs(ref.tau) : std::abs(tau);
  } catch (const Undefined&) {
    return e;
  }
  std::optional<Vec3> m;
  try {
    m = compute_meusnier_point(j);
  } catch (const Undefined&) {
  }
  if (ref.meusnier && m) e.meusnier = (*m - *ref.meusnier).norm() / ref.sphere_radius;
  else if (!ref.meusnier && !m) e.meusnier = 0;
  if (!std::isfinite(e.kappa)) e.kappa = kInf;
  if (!std::isfinite(e.tau)) e.tau = kInf;
  if (!std::isfinite(e.meusnier)) e.meusnier = kInf;
  return e;
}

struct Best {
  double error = kInf;
  double h = 0;
};

/// Best error over h = 1e-1 .. 1e-12 of each quantity.
struct Scan {
  Best kappa, tau, meusnier;
  std::vector<std::pair<double, Errors>> rows;
};

Scan scan(const Invariants& ref, const std::function<CurveJet(double)>& jet_at_step) {
  Scan s;
  for (int k = 1; k <= 12; ++k) {
    const double h = std::pow(10.0, -k);
    const Errors e = errors_of(ref, [&] { return jet_at_step(h); });
    s.rows.push_back({h, e});
    if (e.kappa < s.kappa.error) s.kappa = {e.kappa, h};
    if (e.tau < s.tau.error) s.tau = {e.tau, h};
    if (e.meusnier < s.meusnier.error) s.meusnier = {e.meusnier, h};
  }
  return s;
}

/// An OCCT curve's own derivatives at the point of it nearest to p.
CurveJet occt_jet(const opencascade::handle<Geom_Curve>& c, const Vec3& p) {
  GeomAPI_ProjectPointOnCurve projection(gp_Pnt(p.x(), p.y(), p.z()), c);
  if (projection.NbPoints() == 0) throw std::runtime_error("projection onto the OCCT curve failed");
  gp_Pnt q;
  gp_Vec d1, d2, d3;
  c->D3(projection.LowerDistanceParameter(), q, d1, d2, d3);
  return {Vec3(q.X(), q.Y(), q.Z()), Vec3(d1.X(), d1.Y(), d1.Z()), Vec3(d2.X(), d2.Y(), d2.Z()),
          Vec3(d3.X(), d3.Y(), d3.Z())};
}

// ---- formatting ----

std::string sci(double e) {
  if (e == 0) return "0";
  if (!std::isfinite(e)) return "fails";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", e);
  return buf;
}

std::string with_h(const Best& b) {
  if (!std::isfinite(b.error)) return "fails";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (h=1e-%d)", sci(b.error).c_str(),
                static_cast<int>(std::lround(-std::log10(b.h))));
  return buf;
}

void print_row(const std::string& name, const std::string& quantity, const std::string& ref,
               const std::string& ours, const std::string& fwd, const std::string& cen,
               const std::string& occt) {
  std::cout << "| " << name << " | " << quantity << " | " << ref << " | " << ours << " | " << fwd
            << " | " << cen << " | " << occt << " |\n";
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.16g", v);
  return buf;
}

std::string vec_text(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6f, %.6f, %.6f)", v.x(), v.y(), v.z());
  return buf;
}

// ---- the curve cases ----

struct CurveCase {
  std::string name, curve_id;
  double ours_limit;            // 1e-12 exact, 1e-9 intersection
  std::function<JetL(const Vec3&)> reference_at;  // closed-form jet at the glued point
  bool occt_approximates;       // to_occt() is an approximation
  std::string occt_label;
};

Scene reference_scene(const std::string& file) {
  return Scene(read_file(std::string(C3D_REFERENCE_DIR) + "/" + file));
}

void print_header() {
  std::cout << "| case | quantity | closed form | ours | forward difference (best h) | "
               "central difference (best h) | OCCT approximation |\n"
               "|---|---|---|---|---|---|---|\n";
}

void report_curve(const CurveCase& cc, const std::string& file) {
  SCOPED_TRACE(cc.name);
  Scene s = reference_scene(file);
  const Vec3 p = s.point("P");
  const Invariants ref = reference_invariants(cc.reference_at(p));

  // Ours: the kernel's output for the scene.
  Errors ours;
  ours.kappa = std::abs(s.num("F", "curvature") - ref.kappa) / ref.kappa;
  const double tau = s.num("F", "torsion");
  ours.tau = ref.tau != 0 ? std::abs(tau - ref.tau) / std::abs(ref.tau) : std::abs(tau);
  if (ref.meusnier) {
    ASSERT_TRUE(s.defined("Ms")) << s.reason("Ms");
    ours.meusnier = (s.point("Ms") - *ref.meusnier).norm() / ref.sphere_radius;
  } else {
    EXPECT_FALSE(s.defined("Ms"));
    ours.meusnier = s.defined("Ms") ? kInf : 0.0;
  }
  EXPECT_LE(ours.kappa, cc.ours_limit);
  EXPECT_LE(ours.tau, cc.ours_limit);
  EXPECT_LE(ours.meusnier, cc.ours_limit);

  // Difference quotients of the same curve's positions.
  const CurvePtr curve = as_curve(s.value_of(cc.curve_id));
  const double t0 = curve->nearest_parameter(p);
  // The quotients must be taken at P itself: on the curve's own branch.
  ASSERT_LE((curve->point(t0) - p).norm(), 1e-12) << "P is not on the branch of '" << cc.curve_id << "'";
  const Positions x = [&](double t) { return curve->point(t); };
  const Scan fwd = scan(ref, [&](double h) { return forward_jet(x, t0, h); });
  const Scan cen = scan(ref, [&](double h) { return central_jet(x, t0, h); });

  // OCCT's approximation of the curve, evaluated by its own D3.
  std::optional<Errors> occt;
  if (cc.occt_approximates) {
    const opencascade::handle<Geom_Curve> oc = curve->to_occt();
    occt = errors_of(ref, [&] { return occt_jet(oc, p); });
  }

  // Ours beats every alternative (ties only where both are exact: 0).
  auto beats = [](double ours_error, double other, const char* what) {
    EXPECT_LE(ours_error, other) << what;
    if (other > 0) {
      EXPECT_LT(ours_error, other) << what;
    }
  };
  beats(ours.kappa, fwd.kappa.error, "curvature vs forward");
  beats(ours.kappa, cen.kappa.error, "curvature vs central");
  beats(ours.tau, fwd.tau.error, "torsion vs forward");
  beats(ours.tau, cen.tau.error, "torsion vs central");
  if (ref.meusnier) {
    beats(ours.meusnier, fwd.meusnier.error, "Meusnier vs forward");
    beats(ours.meusnier, cen.meusnier.error, "Meusnier vs central");
  }
  if (occt) {
    beats(ours.kappa, occt->kappa, "curvature vs OCCT");
    beats(ours.tau, occt->tau, "torsion vs OCCT");
    beats(ours.meusnier, occt->meusnier, "Meusnier vs OCCT");
  }

  const std::string na = cc.occt_label;
  print_row(cc.name, "curvature κ (rel)", num(ref.kappa), sci(ours.kappa), with_h(fwd.kappa),
            with_h(cen.kappa), occt ? sci(occt->kappa) : na);
  print_row(cc.name, ref.tau != 0 ? "torsion τ (rel)" : "torsion τ (abs, 1/m)", num(ref.tau),
            sci(ours.tau), with_h(fwd.tau), with_h(cen.tau), occt ? sci(occt->tau) : na);
  if (ref.meusnier) {
    print_row(cc.name, "Meusnier point (rel. to sphere radius)", vec_text(*ref.meusnier),
              sci(ours.meusnier), with_h(fwd.meusnier), with_h(cen.meusnier),
              occt ? sci(occt->meusnier) : na);
  } else {
    auto status = [](const Best& b) {
      return b.error == 0 ? std::string("undefined (correct)") : "defined, wrong";
    };
    print_row(cc.name, "Meusnier point", "undefined (τ = 0)", s.defined("Ms") ? "defined, wrong" : "undefined (correct)",
              status(fwd.meusnier), status(cen.meusnier), na);
  }
  if (cc.name == "helix_right" || cc.name == "two_cylinders") {
    std::cout << "\nerror vs h for " << cc.name << " (κ, τ; forward | central):\n";
    for (std::size_t i = 0; i < fwd.rows.size(); ++i)
      std::cout << "  h=" << sci(fwd.rows[i].first) << "  fwd " << sci(fwd.rows[i].second.kappa)
                << " " << sci(fwd.rows[i].second.tau) << "  | cen " << sci(cen.rows[i].second.kappa)
                << " " << sci(cen.rows[i].second.tau) << "\n";
    std::cout << "\n";
  }
}

TEST(AccuracyReport, CurvesAgainstClosedFormsDifferenceQuotientsAndOcct) {
  print_header();
  const CurveCase cases[] = {
      {"bezier_cubic", "b", 1e-12,
       [](const Vec3& p) { return bezier(bezier_parameter(p, 0.3L)); }, false,
       "exact (Geom_BSplineCurve)"},
      {"ellipse_flat", "e", 1e-12,
       [](const Vec3& p) { return ellipse(std::atan2(L(p.y()) / 2, L(p.x()) / 3)); }, false,
       "exact (Geom_Ellipse)"},
      {"helix_right", "h", 1e-12,
       [](const Vec3& p) {
         L t = std::atan2(L(p.y()), L(p.x()));
         t += 2 * kPiL * std::round((L(p.z()) / 0.5L - t) / (2 * kPiL));
         return helix(t);
       },
       true, ""},
      {"two_cylinders", "i", 1e-9,
       [](const Vec3& p) { return two_cylinders(std::atan2(L(p.y()), L(p.x()))); }, true, ""},
  };
  // OpenCASCADE splits the two loops into four half-loop parts; the variants
  // differ in which one "i" is. P, glued near the reference point, lands on
  // the same point in every variant (IntersectionCurve::nearest_point refines
  // onto the whole of S1 n S2, whichever part it belongs to), but only one
  // part holds it: the difference quotients run along that one.
  std::string two_cylinders_file;
  for (int v = 0; v < 4 && two_cylinders_file.empty(); ++v) {
    const std::string file = "two_cylinders." + std::to_string(v) + ".jsonl";
    Scene s = reference_scene(file);
    const CurvePtr c = as_curve(s.value_of("i"));
    if ((c->point(c->nearest_parameter(s.point("P"))) - s.point("P")).norm() <= 1e-12)
      two_cylinders_file = file;
  }
  ASSERT_FALSE(two_cylinders_file.empty()) << "no variant's part holds P";
  const std::string files[] = {"bezier_cubic.jsonl", "ellipse_flat.jsonl", "helix_right.jsonl",
                               two_cylinders_file};
  for (int i = 0; i < 4; ++i) report_curve(cases[i], files[i]);
  std::cout << "(two_cylinders: " << two_cylinders_file << ")\n";
}

// ---- the saddle: surface curvatures ----

struct SurfaceErrors {
  double K = kInf, H = kInf, k = kInf;  // relative; k: worse of k1, k2
};

/// Errors of a curvature evaluation against z = x^2 - y^2 at (x, y), signs
/// taken with respect to the upward normal.
SurfaceErrors saddle_errors(const PrincipalCurvatures& pc, double x, double y) {
  const L X = x, Y = y, W = 1 + 4 * X * X + 4 * Y * Y;
  const L K = -4 / (W * W), H = 4 * (Y * Y - X * X) / std::pow(W, L(1.5));
  const L root = std::sqrt(H * H - K), k1 = H + root, k2 = H - root;
  const double up = pc.normal.z() > 0 ? 1.0 : -1.0;
  double a = up * pc.k1, b = up * pc.k2;
  if (a < b) std::swap(a, b);
  SurfaceErrors e;
  e.K = std::abs(pc.gaussian - static_cast<double>(K)) / std::abs(static_cast<double>(K));
  e.H = std::abs(up * pc.mean - static_cast<double>(H)) / std::abs(static_cast<double>(H));
  e.k = std::max(std::abs(a - static_cast<double>(k1)) / std::abs(static_cast<double>(k1)),
                 std::abs(b - static_cast<double>(k2)) / std::abs(static_cast<double>(k2)));
  for (double* v : {&e.K, &e.H, &e.k})
    if (!std::isfinite(*v)) *v = kInf;
  return e;
}

TEST(AccuracyReport, SaddleAgainstClosedFormAndDifferenceQuotients) {
  Scene s = reference_scene("saddle.jsonl");
  const Vec3 p = s.point("P");
  PrincipalCurvatures ours;
  ours.k1 = s.num("pc", "k1");
  ours.k2 = s.num("pc", "k2");
  ours.gaussian = s.num("pc", "gaussian");
  ours.mean = s.num("pc", "mean");
  ours.normal = s.vec("pc", "normal");
  const SurfaceErrors e_ours = saddle_errors(ours, p.x(), p.y());
  EXPECT_LE(e_ours.K, 1e-12);
  EXPECT_LE(e_ours.H, 1e-12);
  EXPECT_LE(e_ours.k, 1e-12);

  const SurfacePtr surface = as_surface(s.value_of("s"));
  const Vec2 uv = surface->nearest_uv(p);
  const double u = uv.x(), v = uv.y();
  auto S = [&](double a, double b) { return surface->point(a, b); };
  const Vec3 z = Vec3::Zero();
  auto forward = [&](double h) {
    const Vec3 s00 = S(u, v), s10 = S(u + h, v), s20 = S(u + 2 * h, v), s01 = S(u, v + h),
               s02 = S(u, v + 2 * h), s11 = S(u + h, v + h);
    return SurfaceJet{s00, (s10 - s00) / h, (s01 - s00) / h, (s20 - 2 * s10 + s00) / (h * h),
                      (s11 - s10 - s01 + s00) / (h * h), (s02 - 2 * s01 + s00) / (h * h), z, z, z, z};
  };
  auto central = [&](double h) {
    const Vec3 s00 = S(u, v);
    return SurfaceJet{s00,
                      (S(u + h, v) - S(u - h, v)) / (2 * h),
                      (S(u, v + h) - S(u, v - h)) / (2 * h),
                      (S(u + h, v) - 2 * s00 + S(u - h, v)) / (h * h),
                      (S(u + h, v + h) - S(u + h, v - h) - S(u - h, v + h) + S(u - h, v - h)) /
                          (4 * h * h),
                      (S(u, v + h) - 2 * s00 + S(u, v - h)) / (h * h),
                      z, z, z, z};
  };
  struct BestS {
    Best K, H, k;
  };
  auto scan_s = [&](const std::function<SurfaceJet(double)>& jet) {
    BestS b;
    for (int k = 1; k <= 12; ++k) {
      const double h = std::pow(10.0, -k);
      SurfaceErrors e;
      try {
        e = saddle_errors(compute_principal_curvatures(jet(h)), p.x(), p.y());
      } catch (const Undefined&) {
      }
      if (e.K < b.K.error) b.K = {e.K, h};
      if (e.H < b.H.error) b.H = {e.H, h};
      if (e.k < b.k.error) b.k = {e.k, h};
    }
    return b;
  };
  const BestS fwd = scan_s(forward), cen = scan_s(central);
  for (const auto& [o, f, c, what] :
       {std::tuple{e_ours.K, fwd.K, cen.K, "K"}, std::tuple{e_ours.H, fwd.H, cen.H, "H"},
        std::tuple{e_ours.k, fwd.k, cen.k, "k1,k2"}}) {
    EXPECT_LT(o, f.error) << what << " vs forward";
    // The patch is biquadratic: central differences have no truncation error
    // at all on it, so they are left with rounding alone (a few ulps).
    EXPECT_LE(o, std::max(c.error, 8 * std::numeric_limits<double>::epsilon())) << what << " vs central";
  }
  const L W = 1 + 4 * L(p.x()) * L(p.x()) + 4 * L(p.y()) * L(p.y());
  const std::string na = "exact (Geom_BSplineSurface)";
  print_row("saddle", "Gaussian K (rel)", num(static_cast<double>(-4 / (W * W))), sci(e_ours.K),
            with_h(fwd.K), with_h(cen.K), na);
  print_row("saddle", "mean H (rel)",
            num(static_cast<double>(4 * (L(p.y()) * L(p.y()) - L(p.x()) * L(p.x())) /
                                    std::pow(W, L(1.5)))),
            sci(e_ours.H), with_h(fwd.H), with_h(cen.H), na);
  print_row("saddle", "k1, k2 (rel, worse)", "H ± √(H² − K)", sci(e_ours.k), with_h(fwd.k),
            with_h(cen.k), na);
}

}  // namespace
}  // namespace c3d::test
