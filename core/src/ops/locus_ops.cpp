// Loci: `locus`, the curve a point traces while a driver runs, and
// `locus_surface`, the surface a curve traces. Each sample re-evaluates the
// construction between the driver and the traced object in scratch
// (ops/driver_trace.h); the samples are interpolated piece by piece on
// Chebyshev-Lobatto nodes until the interpolant is within 1e-7 of the model's
// size of the true trace at every midpoint (ops/adaptive_sampling.h).
#include <algorithm>
#include <cmath>

#include "c3d/core/build_inputs.h"
#include "geometry/locus_curve.h"
#include "geometry/locus_surface.h"
#include "ops/adaptive_sampling.h"
#include "ops/driver_trace.h"
#include "ops/field_specs.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

/// Points per initial piece used to measure the size of the trace.
constexpr int kScaleSamples = 8;

struct RunRange {
  double first, last;
  bool whole_period;  // the driver goes once around a closed curve
};

RunRange run_range(const BuildInputs& in, const DriverTrace& trace) {
  const DriverRun& run = trace.run();
  if (in.has("range")) {
    const Vec2 r = in.vec2("range");
    if (!(r.x() < r.y()))
      throw InputRejected("field 'range': expected [t0, t1] with t0 < t1");
    return {r.x(), r.y(), false};
  }
  if (!run.natural_range)
    throw InputRejected("the driver '" + in.ref_id("driver") +
                        (run.field == "angle" ? "' runs by its angle" : "' runs on an unbounded line") +
                        ": give 'range' [t0, t1]");
  return {run.natural_range->first, run.natural_range->second, run.periodic};
}

/// 1e-7 of the trace's size (at least 1e-7 m), the size read off a coarse
/// pass of samples.
/// The pass goes outward from where the driver stands, so that the trace
/// starts on the branches the construction shows.
template <class S, class Points>
double trace_tolerance(const RunRange& r, double current,
                       const std::function<std::optional<S>(double)>& f, Points points_of) {
  BBox box;
  const int n = 4 * kScaleSamples;
  std::vector<double> ts;
  for (int i = 0; i <= n; ++i) ts.push_back(r.first + (r.last - r.first) * i / n);
  std::stable_sort(ts.begin(), ts.end(), [current](double a, double b) {
    return std::abs(a - current) < std::abs(b - current);
  });
  for (double t : ts)
    if (auto s = f(t))
      for (const Vec3& p : points_of(*s)) box.add(p);
  const double size = box.diagonal();
  return 1e-7 * std::max(1.0, size);
}

/// A driver going round a closed curve starts at an arbitrary point of it: a
/// part running through that point is one part, not its two ends.
template <class S>
void join_across_the_start(std::vector<SampledPart<S>>& parts, const RunRange& r) {
  if (!r.whole_period || parts.size() < 2 || parts.front().front().a != r.first ||
      parts.back().back().b != r.last)
    return;
  const double period = r.last - r.first;
  for (auto p : parts.front()) {
    p.a += period;
    p.b += period;
    parts.back().push_back(std::move(p));
  }
  parts.erase(parts.begin());
}

template <class S>
const SampledPart<S>& chosen_part(const BuildInputs& in, const std::vector<SampledPart<S>>& parts,
                                  DriverTrace& trace, const RunRange& r, const char* what) {
  if (parts.empty()) {
    std::string reason;
    trace.at(0.5 * (r.first + r.last), &reason);
    throw Undefined("'" + in.ref_id(what) + "' is undefined for every position of '" +
                    in.ref_id("driver") + "' in the range" + (reason.empty() ? "" : ": " + reason));
  }
  // Modulo the number of parts, as for intersect (a PIP button steps through them).
  return parts[static_cast<std::size_t>(in.integer("index")) % parts.size()];
}

/// The part closes up over the driver's whole period.
template <class S>
bool closes(const std::vector<SampledPart<S>>& parts, const RunRange& r) {
  return r.whole_period && parts.size() == 1 && parts[0].front().a == r.first &&
         parts[0].back().b == r.last;
}

Value build_locus(const BuildInputs& in) {
  DriverTrace trace(in, "point");
  const RunRange r = run_range(in, trace);
  const std::function<std::optional<Vec3>(double)> f = [&](double s) -> std::optional<Vec3> {
    auto v = trace.at(s);
    if (!v) return std::nullopt;
    const auto* p = std::get_if<PointValue>(&*v);
    if (!p) return std::nullopt;  // a point by definition; never another kind
    return p->point;
  };
  SamplingLimits limits{trace_tolerance<Vec3>(r, trace.current(), f, [](const Vec3& p) { return std::vector{p}; })};
  SamplingReport report;
  auto parts = sample_adaptively<Vec3>(
      r.first, r.last, f,
      [](const SampledPiece<Vec3>& p, double t, const Vec3& truth) {
        const auto w = lobatto_weights(p.a, p.b, t);
        Vec3 x = Vec3::Zero();
        for (int k = 0; k < kLobattoNodes; ++k) x += w[0][k] * p.nodes[k];
        return (x - truth).norm();
      },
      limits, report);
  join_across_the_start(parts, r);
  const SampledPart<Vec3>& part = chosen_part(in, parts, trace, r, "point");
  BBox box;
  for (const auto& p : part)
    for (const Vec3& x : p.nodes) box.add(x);
  if (box.diagonal() <= limits.tolerance)
    throw Undefined("'" + in.ref_id("point") + "' stays in one place while '" + in.ref_id("driver") +
                    "' runs: its locus is a single point");
  const bool periodic =
      closes(parts, r) && (part.front().nodes.front() - part.back().nodes.back()).norm() <= limits.tolerance;
  return CurveValue{std::make_shared<LocusCurve>(part, periodic)};
}

/// Fractions of the traced curve's range where the trace surface is checked.
constexpr int kSurfaceChecks = 8;

Value build_locus_surface(const BuildInputs& in) {
  DriverTrace trace(in, "curve");
  const RunRange r = run_range(in, trace);
  const std::function<std::optional<CurvePtr>(double)> f = [&](double s) -> std::optional<CurvePtr> {
    auto v = trace.at(s);
    if (!v) return std::nullopt;
    CurvePtr c = as_curve(*v);
    if (!c) return std::nullopt;
    return c;
  };
  SamplingLimits limits{trace_tolerance<CurvePtr>(r, trace.current(), f, [](const CurvePtr& c) {
    std::vector<Vec3> pts;
    for (int i = 0; i <= kSurfaceChecks; ++i) pts.push_back(point_at_fraction(*c, double(i) / kSurfaceChecks));
    return pts;
  })};
  SamplingReport report;
  auto parts = sample_adaptively<CurvePtr>(
      r.first, r.last, f,
      [](const SampledPiece<CurvePtr>& p, double t, const CurvePtr& truth) {
        const auto w = lobatto_weights(p.a, p.b, t);
        double worst = 0;
        for (int i = 0; i <= kSurfaceChecks; ++i) {
          const double u = double(i) / kSurfaceChecks;
          Vec3 x = Vec3::Zero();
          for (int k = 0; k < kLobattoNodes; ++k) x += w[0][k] * point_at_fraction(*p.nodes[k], u);
          worst = std::max(worst, (x - point_at_fraction(*truth, u)).norm());
        }
        return worst;
      },
      limits, report);
  join_across_the_start(parts, r);
  const SampledPart<CurvePtr>& part = chosen_part(in, parts, trace, r, "curve");
  return SurfaceValue{std::make_shared<LocusSurface>(part, closes(parts, r))};
}

FieldSpec support_field() {
  return optional(ref_list("support", KindSet::all(), 0, 1 << 20,
                           "filled by the kernel: every object the trace re-evaluates or reads"));
}

FieldSpec driver_field() {
  return ref("driver", KindSet::all(),
             "a point glued to a curve (its parameter runs) or an object with an angle (a helix, "
             "sweep or revolution: its angle runs, in degrees)");
}

FieldSpec range_field() {
  return optional(vec2("range", "[t0, t1] of the driver's parameter (default: its whole curve)"));
}

FieldSpec index_field() {
  return settable(defaulted(integer("index", 0, 1000, "which part (modulo the number of parts), default 0"),
                            int64_t{0}));
}

}  // namespace

void register_locus_ops(OperationRegistry& r) {
  r.add({.name = "locus",
         .menu = Menu::Construct,
         .result = Kind::Curve,
         .fields = {ref("point", kPoint, "the traced point"), driver_field(), range_field(),
                    index_field(), support_field()},
         .build = build_locus,
         .help = "Curve traced by a point while a driver (a glued point, or an angle) runs along "
                 "its range; parts where the point is undefined are separate (index)."});
  r.add({.name = "locus_surface",
         .menu = Menu::ThreeD,
         .result = Kind::Surface,
         .fields = {ref("curve", kCurveKinds, "the traced curve"), driver_field(), range_field(),
                    index_field(), support_field()},
         .build = build_locus_surface,
         .help = "Surface traced by a curve while a driver (a glued point, or an angle) runs "
                 "along its range."});
}

}  // namespace c3d::ops
