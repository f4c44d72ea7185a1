#include "c3d/sim/render/curve_sampling.h"

#include <cmath>

namespace c3d::sim::render {

namespace {

struct Node {
  double t;
  Vec3 p, d;  // point, unit tangent (zero where the derivative vanishes)
};

Node node(const CurveGeometry& c, double t) {
  const CurveJet j = c.jet(t);
  const double n = j.d1.norm();
  return {t, j.p, n > 1e-300 ? Vec3(j.d1 / n) : Vec3::Zero()};
}

bool needs_split(const Node& a, const Node& b, const Node& m, double tolerance) {
  const double cos_turn = a.d.dot(b.d);
  if (cos_turn < std::cos(4.0 * M_PI / 180.0)) return true;
  const Vec3 chord = b.p - a.p;
  const double len = chord.norm();
  const Vec3 off = m.p - a.p;
  const double dev = len > 0 ? (off - off.dot(chord) / (len * len) * chord).norm() : off.norm();
  return dev > tolerance;
}

}  // namespace

CurveSamples sample_curve(const CurveGeometry& c, double tolerance, double t0, double t1) {
  constexpr int kStart = 96;
  constexpr std::size_t kMax = 4096;
  CurveSamples out;
  out.closed = c.is_periodic() || c.is_closed();
  std::vector<Node> nodes;
  for (int i = 0; i <= kStart; ++i) nodes.push_back(node(c, t0 + (t1 - t0) * i / kStart));
  for (int pass = 0; pass < 6 && nodes.size() < kMax; ++pass) {
    std::vector<Node> next;
    next.push_back(nodes[0]);
    bool split_any = false;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
      const Node m = node(c, 0.5 * (nodes[i].t + nodes[i + 1].t));
      if (nodes.size() + next.size() < kMax && needs_split(nodes[i], nodes[i + 1], m, tolerance)) {
        next.push_back(m);
        split_any = true;
      }
      next.push_back(nodes[i + 1]);
    }
    nodes.swap(next);
    if (!split_any) break;
  }
  if (out.closed) nodes.pop_back();  // the end repeats the start
  for (const auto& n : nodes) {
    out.parameters.push_back(n.t);
    out.points.push_back(n.p);
  }
  return out;
}

CurveSamples sample_curve(const CurveGeometry& c, double tolerance) {
  return sample_curve(c, tolerance, c.first_parameter(), c.last_parameter());
}

}  // namespace c3d::sim::render
