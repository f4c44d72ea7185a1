// The SVG curvature plot of the report: kappa against arc length, sampled
// from the curve's exact jets (compute_curvature), the task's point marked.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "c3d/core/curve_differential_geometry.h"
#include "c3d/core/errors.h"
#include "c3d/core/number_text.h"
#include "c3d/grader/html_report.h"
#include "html_text.h"

namespace c3d::grader {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string label(double v) { return number_text(v, 3); }

}  // namespace

std::string curvature_plot_svg(const CurveGeometry& curve, const Vec3& at, double student_kappa,
                               const std::string& title) {
  constexpr int kSamples = 200;
  constexpr double W = 560, H = 260, left = 60, right = 20, top = 30, bottom = 40;
  const double t0 = curve.first_parameter(), t1 = curve.last_parameter();
  if (!(t1 > t0) || !std::isfinite(t1 - t0)) return "";
  std::vector<double> s(kSamples + 1, 0), k(kSamples + 1, 0);
  std::vector<bool> ok(kSamples + 1, false);
  double kmax = 0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = t0 + (t1 - t0) * i / kSamples;
    if (i > 0) {
      try {
        s[i] = s[i - 1] + integrate_arc_length(curve, t0 + (t1 - t0) * (i - 1) / kSamples, t);
      } catch (const Error&) {
        s[i] = s[i - 1];
      }
    }
    try {
      k[i] = compute_curvature(curve.jet(t));
      ok[i] = std::isfinite(k[i]);
      if (ok[i]) kmax = std::max(kmax, k[i]);
    } catch (const Error&) {
    }
  }
  if (student_kappa > 0 && std::isfinite(student_kappa)) kmax = std::max(kmax, student_kappa);
  if (!(kmax > 0) || !(s.back() > 0)) return "";
  kmax *= 1.1;
  const double total = s.back();
  auto X = [&](double v) { return left + (W - left - right) * v / total; };
  auto Y = [&](double v) { return H - bottom - (H - top - bottom) * v / kmax; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" class=\"curvature-plot\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << left << "\" y=\"18\" font-size=\"13\">" << html_escape(title) << "</text>\n";
  o << "<line x1=\"" << left << "\" y1=\"" << fmt(Y(0)) << "\" x2=\"" << W - right << "\" y2=\"" << fmt(Y(0))
    << "\" stroke=\"#444\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\""
    << fmt(Y(0)) << "\" stroke=\"#444\"/>\n";
  o << "<text x=\"" << left << "\" y=\"" << H - 12 << "\" font-size=\"11\">0</text><text x=\"" << W - right - 40
    << "\" y=\"" << H - 12 << "\" font-size=\"11\">s = " << label(total) << " m</text>\n";
  o << "<text x=\"4\" y=\"" << fmt(Y(kmax / 1.1)) << "\" font-size=\"11\">" << label(kmax / 1.1) << "</text><text x=\"4\" y=\""
    << fmt(Y(0)) << "\" font-size=\"11\">0</text><text x=\"4\" y=\"" << top - 4 << "\" font-size=\"11\">&#954; (1/m)</text>\n";
  o << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\"";
  for (int i = 0; i <= kSamples; ++i)
    if (ok[i]) o << fmt(X(s[i])) << "," << fmt(Y(k[i])) << " ";
  o << "\"/>\n";
  // The task's point: its arc length from the start, and its curvature.
  try {
    const double tp = curve.nearest_parameter(at);
    const double sp = integrate_arc_length(curve, t0, tp);
    const double kp = compute_curvature(curve.jet(tp));
    o << "<circle cx=\"" << fmt(X(sp)) << "\" cy=\"" << fmt(Y(kp)) << "\" r=\"4\" fill=\"#d62728\"/>\n";
    o << "<text x=\"" << fmt(X(sp) + 6) << "\" y=\"" << fmt(Y(kp) - 6) << "\" font-size=\"11\">P: &#954; = "
      << label(kp) << "</text>\n";
  } catch (const Error&) {
  }
  if (student_kappa > 0 && std::isfinite(student_kappa))
    o << "<line x1=\"" << left << "\" y1=\"" << fmt(Y(student_kappa)) << "\" x2=\"" << W - right << "\" y2=\""
      << fmt(Y(student_kappa)) << "\" stroke=\"#ff7f0e\" stroke-dasharray=\"6,4\"/><text x=\"" << W - right - 150
      << "\" y=\"" << fmt(Y(student_kappa) - 4) << "\" font-size=\"11\">student: " << label(student_kappa)
      << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace c3d::grader
