#include "geometry/occt_curve.h"

#include <Bnd_Box.hxx>
#include <BndLib_Add3dCurve.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>

#include "canonical.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"

namespace c3d {

OcctCurve::OcctCurve(opencascade::handle<Geom_Curve> curve)
    : curve_(std::move(curve)),
      first_(curve_->FirstParameter()),
      last_(curve_->LastParameter()),
      periodic_(curve_->IsPeriodic()),
      samples_(64) {
  if (auto bs = opencascade::handle<Geom_BSplineCurve>::DownCast(curve_))
    samples_ = 16 * bs->NbKnots() + 16;
}

CurveJet OcctCurve::jet(double t) const {
  return detail::occt_guarded("the curve's derivatives", [&] {
    gp_Pnt p;
    gp_Vec d1, d2, d3;
    curve_->D3(t, p, d1, d2, d3);
    return CurveJet{to_vec3(p), to_vec3(d1), to_vec3(d2), to_vec3(d3)};
  });
}

Vec3 OcctCurve::point(double t) const {
  return detail::occt_guarded("the curve's point", [&] { return to_vec3(curve_->Value(t)); });
}

BBox OcctCurve::bbox() const {
  return detail::occt_guarded("the curve's box", [&] {
    Bnd_Box box;
    BndLib_Add3dCurve::AddOptimal(GeomAdaptor_Curve(curve_), 0.0, box);
    return to_bbox(box);
  });
}

std::vector<double> OcctCurve::breakpoints() const {
  std::vector<double> out;
  if (auto bs = opencascade::handle<Geom_BSplineCurve>::DownCast(curve_))
    for (int i = 1; i <= bs->NbKnots(); ++i) out.push_back(bs->Knot(i));
  return out;
}

void OcctCurve::append_canonical(std::string& out) const {
  if (auto bs = opencascade::handle<Geom_BSplineCurve>::DownCast(curve_)) {
    out += "bspline ";
    canonical::append(out, static_cast<int64_t>(bs->Degree()));
    for (int i = 1; i <= bs->NbPoles(); ++i) {
      canonical::append(out, to_vec3(bs->Pole(i)));
      canonical::append(out, bs->Weight(i));
    }
    for (int i = 1; i <= bs->NbKnots(); ++i) {
      canonical::append(out, bs->Knot(i));
      canonical::append(out, static_cast<int64_t>(bs->Multiplicity(i)));
    }
    return;
  }
  CurveGeometry::append_canonical(out);
}

}  // namespace c3d
