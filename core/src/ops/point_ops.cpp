// Free points, glued points (point_on) and midpoints.
#include "c3d/core/build_inputs.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

Value build_point(const BuildInputs& in) { return PointValue{in.vec3("at")}; }

/// The point of `object` that a glued point stands on, from near, t or uv.
Vec3 glued_position(const BuildInputs& in) {
  const Value& object = in.ref("object");
  if (CurvePtr c = as_curve(object)) {
    if (in.has("uv")) throw InputRejected("field 'uv' is for surfaces; a curve takes 't' or 'near'");
    if (in.has("t")) return c->point(c->normalize_parameter(in.number("t")));
    return c->nearest_point(in.vec3("near"));
  }
  if (in.has("t")) throw InputRejected("field 't' is for curves; a surface takes 'uv' or 'near'");
  if (auto* solid = std::get_if<SolidValue>(&object)) {
    if (in.has("uv")) throw InputRejected("field 'uv' is ambiguous on a solid; give 'near'");
    const Vec3 q = in.vec3("near");
    const SurfaceGeometry& face = *solid->solid->faces()[solid->solid->nearest_face(q)];
    const Vec2 uv = face.nearest_uv(q);
    return face.point(uv.x(), uv.y());
  }
  SurfacePtr s = as_surface(object);
  const Vec2 uv = in.has("uv") ? s->normalize_uv(in.vec2("uv")) : s->nearest_uv(in.vec3("near"));
  return s->point(uv.x(), uv.y());
}

Value build_point_on(const BuildInputs& in) { return PointValue{glued_position(in)}; }

Value build_midpoint(const BuildInputs& in) {
  const auto pts = in.refs("of");
  return PointValue{0.5 * (point_of(*pts[0]) + point_of(*pts[1]))};
}

}  // namespace

void register_point_ops(OperationRegistry& r) {
  r.add({.name = "point",
         .menu = Menu::Points,
         .result = Kind::Point,
         .fields = {vec3("at", "position in metres")},
         .build = build_point,
         .move = [](const BuildInputs&, const Vec3& to) {
           return std::vector<std::pair<std::string, FieldValue>>{{"at", to}};
         },
         .help = "Free point at a position; it can be dragged."});
  r.add({.name = "point_on",
         .menu = Menu::Points,
         .result = Kind::Point,
         .fields = {ref("object", kCurveKinds | kSurfaceKinds, "the curve or surface to glue to"),
                    optional(vec3("near", "the glued point is the object's point nearest to this")),
                    settable(optional(number("t", -1e9, 1e9, false, "curve parameter"))),
                    optional(vec2("uv", "surface parameters"))},
         .one_of = {{{"near"}, {"t"}, {"uv"}}},
         .build = build_point_on,
         // Dragging glues the point to the object's point nearest the pen.
         .move = [](const BuildInputs&, const Vec3& to) {
           return std::vector<std::pair<std::string, FieldValue>>{
               {"near", to}, {"t", std::monostate{}}, {"uv", std::monostate{}}};
         },
         .help = "Point glued to a curve or surface; dragging moves it along the object."});
  r.add({.name = "midpoint",
         .menu = Menu::Construct,
         .result = Kind::Point,
         .fields = {ref_list("of", kPoint, 2, 2, "two points")},
         .build = build_midpoint,
         .help = "Midpoint of two points."});
}

}  // namespace c3d::ops
