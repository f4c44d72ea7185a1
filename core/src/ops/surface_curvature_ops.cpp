// Construct3D's surface curvature tools at a surface point: the Dupin
// indicatrix, the normal section, the osculating paraboloid and the asymptotic
// directions, all from the exact principal curvatures.
#include <limits>

#include "c3d/core/errors.h"

#include "c3d/core/build_inputs.h"
#include "c3d/core/dupin_indicatrix_curve.h"
#include "c3d/core/surface_curvature_tools.h"
#include "ops/field_specs.h"
#include "ops/intersection_parts.h"
#include "ops/on_object.h"
#include "ops/register_ops.h"
#include "ops/surface_point_inputs.h"

namespace c3d::ops {

namespace {

Value build_dupin_indicatrix(const BuildInputs& in) {
  const DupinIndicatrix d = compute_dupin_indicatrix(jet_at_point(in), in.number("scale"));
  return CurveValue{std::make_shared<DupinIndicatrixCurve>(d)};
}

Value build_asymptotic_directions(const BuildInputs& in) {
  const SurfaceJet j = jet_at_point(in);
  const auto dirs = compute_asymptotic_directions(j);
  return LineValue{j.p, dirs[static_cast<std::size_t>(in.integer("index"))], std::nullopt};
}

Value build_osculating_paraboloid(const BuildInputs& in) {
  return SurfaceValue{make_osculating_paraboloid(jet_at_point(in), in.number("scale"))};
}

/// The section curve is the part of surface n plane through the point (the
/// plane may cut the surface in several parts); circles and lines become
/// curves, so that the result has one kind.
Value build_normal_section(const BuildInputs& in) {
  const SurfaceJet j = jet_at_point(in);
  const NormalSectionPlane plane = compute_normal_section_plane(j, direction_at(in, j.p));
  const std::vector<Value> parts = intersection_parts(in.ref("surface"), PlaneValue{plane.point, plane.normal});
  CurvePtr best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Value& part : parts) {
    const CurvePtr c = as_curve(part);
    if (!c) continue;
    try {
      const double dist = (c->nearest_point(j.p) - j.p).norm();
      // A part whose ends cannot be refined onto both surfaces (OCCT's seed
      // ending at a seam) could not be shown or printed: not a candidate.
      (void)c->point(c->first_parameter());
      (void)c->point(c->last_parameter());
      if (dist < best_d) best_d = dist, best = c;
    } catch (const Undefined&) {
    }
  }
  BBox box;
  box.add(j.p);
  if (best) box = best->cached_bbox(), box.add(j.p);
  if (!best || !(best_d <= on_object_tolerance(box)))
    throw Undefined("the section of '" + in.ref_id("surface") + "' by the normal plane has no part through '" +
                    in.ref_id("point") + "'");
  return CurveValue{best};
}

}  // namespace

void register_surface_curvature_ops(OperationRegistry& r) {
  r.add({.name = "dupin_indicatrix", .title = "Dupin indicatrix", .menu = Menu::Diffgeo, .result = Kind::Curve,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface"),
                    settable(defaulted(positive("scale", "size factor of the conics (m per sqrt m), default 1"), 1.0))},
         .build = build_dupin_indicatrix,
         .help = "Conics k1 x^2 + k2 y^2 = +-1 in the tangent plane (ellipse, two hyperbolas or two lines)."});
  r.add({.name = "normal_section", .menu = Menu::Diffgeo, .result = Kind::Curve,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface"),
                    ref("direction", KindSet{Kind::Line} | kCurveKinds, "a tangent line or a curve through the point")},
         .build = build_normal_section,
         .help = "The surface cut by the plane of the normal and a tangent direction; its curvature "
                 "at the point is the normal curvature."});
  r.add({.name = "osculating_paraboloid", .menu = Menu::Diffgeo, .result = Kind::Surface,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface"),
                    settable(defaulted(positive("scale", "half-size of the patch over the tangent plane (m), default 1"), 1.0))},
         .build = build_osculating_paraboloid,
         .help = "z = (k1 x^2 + k2 y^2)/2 over the tangent plane: second-order contact."});
  r.add({.name = "asymptotic_directions", .menu = Menu::Diffgeo, .result = Kind::Line,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface"),
                    settable(defaulted(integer("index", 0, 1, "which of the two, default 0"), int64_t{0}))},
         .build = build_asymptotic_directions,
         .help = "Line through the point along a direction of normal curvature 0 (hyperbolic points; "
                 "index 0 or 1)."});
}

}  // namespace c3d::ops
