// Free-form curves and surfaces: B-splines, interpolation, NURBS surfaces.
#include <GeomAPI_Interpolate.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TColgp_HArray1OfPnt.hxx>

#include "c3d/core/build_inputs.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_curve.h"
#include "geometry/occt_surface.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

/// Degree given or the field's default lowered to n-1; an explicit degree
/// above n-1 rejects the command.
int degree_for(const BuildInputs& in, const char* field, int n, const char* what) {
  if (!in.has(field)) return static_cast<int>(std::min<int64_t>(in.integer(field), n - 1));
  const int64_t d = in.integer(field);
  if (d > n - 1)
    throw InputRejected(std::string("field '") + field + "': degree " + std::to_string(d) +
                        " needs at least " + std::to_string(d + 1) + " " + what + ", got " +
                        std::to_string(n));
  return static_cast<int>(d);
}

/// Clamped uniform knots on [0, 1] for n poles of degree p.
void uniform_knots(int n, int p, TColStd_Array1OfReal& knots, TColStd_Array1OfInteger& mults) {
  const int spans = n - p;
  knots.Resize(1, spans + 1, false);
  mults.Resize(1, spans + 1, false);
  for (int i = 0; i <= spans; ++i) {
    knots.SetValue(i + 1, static_cast<double>(i) / spans);
    mults.SetValue(i + 1, (i == 0 || i == spans) ? p + 1 : 1);
  }
}

Value build_bspline(const BuildInputs& in) {
  const auto pts = in.refs("control");
  const int n = static_cast<int>(pts.size());
  const int p = degree_for(in, "degree", n, "control points");
  TColgp_Array1OfPnt poles(1, n);
  for (int i = 0; i < n; ++i) poles.SetValue(i + 1, to_gp_pnt(point_of(*pts[i])));
  TColStd_Array1OfReal knots(1, 2);
  TColStd_Array1OfInteger mults(1, 2);
  uniform_knots(n, p, knots, mults);
  return CurveValue{std::make_shared<OcctCurve>(opencascade::handle<Geom_Curve>(new Geom_BSplineCurve(poles, knots, mults, p)))};
}

Value build_interpolate(const BuildInputs& in) {
  const auto pts = in.refs("through");
  const int n = static_cast<int>(pts.size());
  opencascade::handle<TColgp_HArray1OfPnt> arr = new TColgp_HArray1OfPnt(1, n);
  for (int i = 0; i < n; ++i) {
    const Vec3 p = point_of(*pts[i]);
    if (i > 0 && (p - point_of(*pts[i - 1])).norm() <= kCoincidence * std::max(1.0, p.norm()))
      throw Undefined("two consecutive points coincide, so no curve passes through them in order");
    arr->SetValue(i + 1, to_gp_pnt(p));
  }
  GeomAPI_Interpolate interp(arr, false, 1e-9);
  interp.Perform();
  if (!interp.IsDone()) throw Undefined("OpenCASCADE could not interpolate these points");
  return CurveValue{std::make_shared<OcctCurve>(opencascade::handle<Geom_Curve>(interp.Curve()))};
}

Value build_nurbs_surface(const BuildInputs& in) {
  const auto grid = in.ref_grid("control");
  const int nu = static_cast<int>(grid.size()), nv = static_cast<int>(grid.front().size());
  const int pu = degree_for(in, "degree_u", nu, "rows of control points");
  const int pv = degree_for(in, "degree_v", nv, "columns of control points");
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) poles.SetValue(i + 1, j + 1, to_gp_pnt(point_of(*grid[i][j])));
  TColStd_Array1OfReal uk(1, 2), vk(1, 2);
  TColStd_Array1OfInteger um(1, 2), vm(1, 2);
  uniform_knots(nu, pu, uk, um);
  uniform_knots(nv, pv, vk, vm);
  opencascade::handle<Geom_BSplineSurface> s;
  if (in.has("weights")) {
    const auto& w = in.number_grid("weights");
    if (static_cast<int>(w.size()) != nu ||
        std::any_of(w.begin(), w.end(), [&](const auto& row) { return static_cast<int>(row.size()) != nv; }))
      throw InputRejected("field 'weights': expected " + std::to_string(nu) + "x" +
                          std::to_string(nv) + " weights, one per control point");
    TColStd_Array2OfReal weights(1, nu, 1, nv);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) weights.SetValue(i + 1, j + 1, w[i][j]);
    s = new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, pu, pv);
  } else {
    s = new Geom_BSplineSurface(poles, uk, vk, um, vm, pu, pv);
  }
  return SurfaceValue{std::make_shared<OcctSurface>(opencascade::handle<Geom_Surface>(s))};
}

Value build_interpolate_surface(const BuildInputs& in) {
  const auto grid = in.ref_grid("through");
  const int nu = static_cast<int>(grid.size()), nv = static_cast<int>(grid.front().size());
  TColgp_Array2OfPnt pts(1, nu, 1, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) pts.SetValue(i + 1, j + 1, to_gp_pnt(point_of(*grid[i][j])));
  GeomAPI_PointsToBSplineSurface fit;
  // Iso-parametric (uniform) parameters: chord-length parameters distort the
  // curvature of the interpolant by over 10% on a regular grid.
  fit.Interpolate(pts, Approx_IsoParametric);
  if (!fit.IsDone()) throw Undefined("OpenCASCADE could not interpolate this grid of points");
  return SurfaceValue{std::make_shared<OcctSurface>(opencascade::handle<Geom_Surface>(fit.Surface()))};
}

}  // namespace

void register_curve_surface_ops(OperationRegistry& r) {
  r.add({.name = "bspline", .menu = Menu::ThreeD, .result = Kind::Curve,
         .fields = {ref_list("control", kPoint, 2, 1000, "control points"),
                    settable(defaulted(integer("degree", 1, 25, "default 3, at most n-1"), int64_t{3}))},
         .build = build_bspline,
         .help = "Clamped B-spline with uniform interior knots on [0, 1]."});
  r.add({.name = "interpolate", .menu = Menu::ThreeD, .result = Kind::Curve,
         .fields = {ref_list("through", kPoint, 2, 1000, "points in order")},
         .build = build_interpolate, .help = "Cubic B-spline through the points in order."});
  r.add({.name = "nurbs_surface", .menu = Menu::ThreeD, .result = Kind::Surface,
         .fields = {ref_grid("control", kPoint, 2, 64, "rows of control points"),
                    settable(defaulted(integer("degree_u", 1, 25, "default 3, at most rows-1"), int64_t{3})),
                    settable(defaulted(integer("degree_v", 1, 25, "default 3, at most columns-1"), int64_t{3})),
                    optional(make_field("weights", FieldType::NumberGrid))},
         .build = build_nurbs_surface,
         .help = "NURBS surface with clamped uniform knots on [0, 1]^2."});
  r.add({.name = "interpolate_surface", .menu = Menu::ThreeD, .result = Kind::Surface,
         .fields = {ref_grid("through", kPoint, 2, 64, "rows of points")},
         .build = build_interpolate_surface, .help = "Surface through a grid of points."});
}

}  // namespace c3d::ops
