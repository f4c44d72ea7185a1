#pragma once
// Internal: adaptive sampling of a function of the driver's parameter (a
// locus point, a traced curve) into interpolating pieces on Chebyshev-Lobatto
// nodes. A piece is kept when the interpolant agrees with the true function
// within the tolerance at every midpoint between its nodes; otherwise it is
// halved. Where the function is undefined the sampling bisects down to a
// minimal width and leaves a gap: the result is a list of parts, each a run
// of adjacent pieces.
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/chebyshev_lobatto.h"

namespace c3d::ops {

template <class S>
struct SampledPiece {
  double a, b;
  std::array<S, kLobattoNodes> nodes;
};

template <class S>
using SampledPart = std::vector<SampledPiece<S>>;

struct SamplingLimits {
  double tolerance;              // at the midpoints, in metres
  int initial_pieces = 8;        // the range is cut so before any check
  int max_depth = 24;            // halvings below an initial piece
  double min_width_ratio = 1e-9; // of the range: where a gap's ends are resolved
  long max_evaluations = 200000; // beyond, pieces are kept as they are (unresolved)
};

/// What the sampling did (for accuracy reports and benchmarks).
struct SamplingReport {
  long evaluations = 0;
  double max_deviation = 0;  // largest midpoint deviation among kept pieces
  int unresolved = 0;        // pieces kept at the depth limit above the tolerance
};

/// Samples f over [t0, t1]. deviation(piece, t, f(t)) is the distance of the
/// piece's interpolant at t from the true value.
template <class S>
std::vector<SampledPart<S>> sample_adaptively(
    double t0, double t1, const std::function<std::optional<S>(double)>& f,
    const std::function<double(const SampledPiece<S>&, double, const S&)>& deviation,
    const SamplingLimits& limits, SamplingReport& report) {
  std::vector<SampledPart<S>> parts;
  const double min_width = (t1 - t0) * limits.min_width_ratio;
  bool in_gap = true;
  auto keep = [&](SampledPiece<S>&& p) {
    if (in_gap || parts.empty()) parts.emplace_back();
    parts.back().push_back(std::move(p));
    in_gap = false;
  };
  std::function<void(double, double, int)> refine = [&](double a, double b, int depth) {
    SampledPiece<S> piece{a, b, {}};
    int defined_nodes = 0;
    for (int j = 0; j < kLobattoNodes; ++j) {
      ++report.evaluations;
      if (auto v = f(lobatto_node(a, b, j))) piece.nodes[j] = std::move(*v), ++defined_nodes;
    }
    // Undefined at every node: a gap (a defined stretch narrower than the
    // nodes' spacing would be missed; the initial pieces keep that small).
    if (defined_nodes == 0) {
      in_gap = true;
      return;
    }
    const bool defined = defined_nodes == kLobattoNodes;
    const bool last_level = depth >= limits.max_depth || (b - a) <= min_width ||
                            report.evaluations > limits.max_evaluations;
    if (defined) {
      double worst = 0;
      for (int j = 0; j < kLobattoDegree; ++j) {
        const double t = lobatto_midpoint(a, b, j);
        ++report.evaluations;
        const auto truth = f(t);
        const double d = truth ? deviation(piece, t, *truth) : HUGE_VAL;
        worst = std::max(worst, d);
        if (d > limits.tolerance && !last_level) break;
      }
      if (worst <= limits.tolerance || (last_level && std::isfinite(worst))) {
        if (worst > limits.tolerance) ++report.unresolved;
        report.max_deviation = std::max(report.max_deviation, worst);
        keep(std::move(piece));
        return;
      }
    }
    if (last_level) {
      in_gap = true;  // undefined somewhere in a minimal piece: the parts end here
      return;
    }
    const double m = 0.5 * (a + b);
    refine(a, m, depth + 1);
    refine(m, b, depth + 1);
  };
  for (int i = 0; i < limits.initial_pieces; ++i) {
    const double a = i == 0 ? t0 : t0 + (t1 - t0) * i / limits.initial_pieces;
    const double b = i + 1 == limits.initial_pieces ? t1 : t0 + (t1 - t0) * (i + 1) / limits.initial_pieces;
    refine(a, b, 0);
  }
  return parts;
}

}  // namespace c3d::ops
