// Sweeps: the exact helix, helical sweeps of every profile kind, general
// (translational) sweeps and surfaces of revolution.
#include <cmath>

#include "c3d/core/build_inputs.h"
#include "geometry/analytic_curves.h"
#include "geometry/sweep_surfaces.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

constexpr double kRadians = M_PI / 180.0;

/// c from `parameter` or `height` (= 2 pi c).
double screw_parameter(const BuildInputs& in) {
  return in.has("parameter") ? in.number("parameter") : in.number("height") / (2 * M_PI);
}

ScrewMotion motion_about(const LineValue& axis, double c) { return {axis.point, axis.direction, c}; }

Value build_helix(const BuildInputs& in) {
  const auto& axis = in.ref_as<LineValue>("axis");
  return CurveValue{std::make_shared<HelixCurve>(axis.point, axis.direction,
                                                 point_of(in.ref("point")), screw_parameter(in),
                                                 in.number("angle") * kRadians)};
}

Value build_helical_sweep(const BuildInputs& in) {
  const auto& axis = in.ref_as<LineValue>("axis");
  const double c = screw_parameter(in), angle = in.number("angle") * kRadians;
  const Value& profile = in.ref("profile");
  if (auto* p = std::get_if<PointValue>(&profile))
    return CurveValue{std::make_shared<HelixCurve>(axis.point, axis.direction, p->point, c, angle)};
  if (auto* s = std::get_if<SphereValue>(&profile))
    return SurfaceValue{
        std::make_shared<TubularHelicoid>(s->center, s->radius, motion_about(axis, c), angle)};
  return SurfaceValue{
      std::make_shared<HelicalSweepSurface>(as_curve(profile), motion_about(axis, c), angle)};
}

Value build_revolve(const BuildInputs& in) {
  const auto& axis = in.ref_as<LineValue>("axis");
  return SurfaceValue{std::make_shared<HelicalSweepSurface>(
      as_curve(in.ref("profile")), motion_about(axis, 0.0), in.number("angle") * kRadians)};
}

Value build_general_sweep(const BuildInputs& in) {
  const CurvePtr path = as_curve(in.ref("path"));
  std::vector<SurfacePtr> surfaces;
  for (const Value* p : in.refs("profiles"))
    surfaces.push_back(std::make_shared<TranslationSurface>(as_curve(*p), path));
  if (surfaces.size() == 1) return SurfaceValue{surfaces.front()};
  return SurfaceValue{std::make_shared<PatchedSurface>(std::move(surfaces))};
}

FieldSpec angle_field(double default_degrees) {
  return settable(defaulted(number("angle", 0, 36000, true,
                                   "degrees, default " + std::to_string(int(default_degrees))),
                            default_degrees));
}
FieldSpec parameter_field() {
  return settable(optional(number("parameter", -1e6, 1e6, false, "c: advance per radian (m)")));
}
FieldSpec height_field() {
  return settable(optional(number("height", -1e7, 1e7, false, "h = 2 pi c: advance per turn (m)")));
}

}  // namespace

void register_sweep_ops(OperationRegistry& r) {
  r.add({.name = "helix", .menu = Menu::Transform, .result = Kind::Curve,
         .fields = {ref("axis", kLine), ref("point", kPoint, "start point"), parameter_field(),
                    height_field(), angle_field(720)},
         .one_of = {{{"parameter"}, {"height"}}},
         .build = build_helix,
         .help = "Exact helix: the point rotated about the axis and moved c per radian along it "
                 "(c > 0 right-handed)."});
  r.add({.name = "helical_sweep", .menu = Menu::Transform, .result = Kind::Surface,
         .fields = {ref("axis", kLine),
                    ref("profile", KindSet{Kind::Point, Kind::Sphere} | kCurveKinds,
                        "point, line, circle, curve or sphere"),
                    parameter_field(), height_field(), angle_field(360)},
         .one_of = {{{"parameter"}, {"height"}}},
         .build = build_helical_sweep,
         .help = "Surface swept by a helical motion (a point gives a helix, a sphere the tubular "
                 "helicoid)."});
  r.add({.name = "general_sweep", .menu = Menu::Transform, .result = Kind::Surface,
         .fields = {ref("path", kCurveKinds, "line or curve"),
                    ref_list("profiles", kCurveKinds, 1, 64, "profile curves")},
         .build = build_general_sweep,
         .help = "Translation surfaces p(u) + l(v) - l(v0), one patch per profile."});
  r.add({.name = "revolve", .menu = Menu::Transform, .result = Kind::Surface,
         .fields = {ref("profile", kCurveKinds), ref("axis", kLine), angle_field(360)},
         .build = build_revolve, .help = "Surface of revolution of a curve about an axis."});
}

}  // namespace c3d::ops
