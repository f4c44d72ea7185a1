#include "geometry/locus_curve.h"

#include <algorithm>

#include <GeomAPI_Interpolate.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_HArray1OfReal.hxx>
#include <TColgp_HArray1OfPnt.hxx>

#include "c3d/core/errors.h"
#include "geometry/occt_convert.h"

namespace c3d {

LocusCurve::LocusCurve(std::vector<ops::SampledPiece<Vec3>> pieces, bool periodic)
    : pieces_(std::move(pieces)), periodic_(periodic) {
  if (pieces_.empty()) throw Error("internal: a locus curve needs at least one piece");
}

const ops::SampledPiece<Vec3>& LocusCurve::piece_at(double& t) const {
  t = normalize_parameter(t);
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const ops::SampledPiece<Vec3>& p) { return x < p.b; });
  if (it == pieces_.end()) --it;
  return *it;
}

CurveJet LocusCurve::jet(double t) const {
  const auto& p = piece_at(t);
  const auto w = lobatto_weights(p.a, p.b, t);
  CurveJet j{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int k = 0; k < kLobattoNodes; ++k) {
    j.p += w[0][k] * p.nodes[k];
    j.d1 += w[1][k] * p.nodes[k];
    j.d2 += w[2][k] * p.nodes[k];
    j.d3 += w[3][k] * p.nodes[k];
  }
  return j;
}

Vec3 LocusCurve::point(double t) const {
  const auto& p = piece_at(t);
  if (t == p.a) return p.nodes.front();
  if (t == p.b) return p.nodes.back();
  const auto w = lobatto_weights(p.a, p.b, t);
  Vec3 x = Vec3::Zero();
  for (int k = 0; k < kLobattoNodes; ++k) x += w[0][k] * p.nodes[k];
  return x;
}

std::vector<double> LocusCurve::breakpoints() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < pieces_.size(); ++i) out.push_back(pieces_[i].a);
  return out;
}

int LocusCurve::search_samples() const {
  return std::max(64, 8 * static_cast<int>(pieces_.size()));
}

opencascade::handle<Geom_Curve> LocusCurve::to_occt() const {
  std::call_once(occt_once_, [this] {
    // A cubic interpolant of the locus in its own parameter, 8 spans per
    // piece: for display, export and OpenCASCADE's topological algorithms.
    constexpr int kPerPiece = 8;
    const int n = static_cast<int>(pieces_.size()) * kPerPiece + (periodic_ ? 0 : 1);
    opencascade::handle<TColgp_HArray1OfPnt> pts = new TColgp_HArray1OfPnt(1, n);
    // A periodic interpolation takes one parameter more than points: the
    // parameter where the curve closes.
    opencascade::handle<TColStd_HArray1OfReal> ts = new TColStd_HArray1OfReal(1, n + (periodic_ ? 1 : 0));
    int k = 1;
    for (const auto& p : pieces_)
      for (int i = 0; i < kPerPiece; ++i, ++k) {
        const double t = p.a + (p.b - p.a) * i / kPerPiece;
        pts->SetValue(k, to_gp_pnt(point(t)));
        ts->SetValue(k, t);
      }
    if (!periodic_) pts->SetValue(n, to_gp_pnt(pieces_.back().nodes.back()));
    ts->SetValue(ts->Upper(), pieces_.back().b);
    try {
      GeomAPI_Interpolate fit(pts, ts, periodic_, 1e-12);
      fit.Perform();
      if (fit.IsDone()) occt_ = fit.Curve();
    } catch (const Standard_Failure&) {
    }
    if (occt_.IsNull())
      throw Undefined("OpenCASCADE could not interpolate the locus (it stands still somewhere)");
  });
  return occt_;
}

}  // namespace c3d
