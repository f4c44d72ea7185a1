#include "c3d/classroom/object_drawing.h"

#include "c3d/core/errors.h"
#include "c3d/core/interaction/user_colors.h"
#include "c3d/core/value_mesh.h"
#include "c3d/sim/render/curve_sampling.h"
#include "geometry_frame.h"

namespace c3d::classroom {

namespace {

using nlohmann::ordered_json;

ordered_json vec(const Vec3& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

ordered_json arrows(const Vec3& origin, const Vec3& a, const Vec3& b, const Vec3& c, double length) {
  return {{"arrows",
           {{"origin", vec(origin)},
            {"axes", ordered_json::array({vec(a * length), vec(b * length), vec(c * length)})},
            {"colors", ordered_json::array({"#e53935", "#43a047", "#1e88e5"})}}}};
}

/// The small closed-form drawing of a value, or null when it needs a binary
/// frame (curves, surfaces, solids) or is not drawn (scalars).
ordered_json closed_form_draw(const Value& v, const DrawingOptions& o) {
  if (const auto* p = std::get_if<PointValue>(&v)) return {{"point", vec(p->point)}};
  if (const auto* l = std::get_if<LineValue>(&v)) {
    if (l->segment) return {{"segment", ordered_json::array({vec(l->segment->first), vec(l->segment->second)})}};
    return {{"segment", ordered_json::array({vec(l->point - o.line_half_length * l->direction),
                                             vec(l->point + o.line_half_length * l->direction)})}};
  }
  if (const auto* p = std::get_if<PlaneValue>(&v))
    return {{"disc", {{"center", vec(p->point)}, {"normal", vec(p->normal)}, {"radius", o.plane_radius}}}};
  if (const auto* s = std::get_if<SphereValue>(&v))
    return {{"sphere", {{"center", vec(s->center)}, {"radius", s->radius}}}};
  if (const auto* f = std::get_if<FrameValue>(&v))
    return arrows(f->origin, f->tangent, f->normal, f->binormal, o.arrow_length);
  if (const auto* k = std::get_if<CurvaturesValue>(&v))
    return arrows(k->point, k->dir1, k->dir2, k->normal, o.arrow_length);
  return nullptr;
}

/// What a label may show besides the id.
ordered_json value_summary(const Value& v) {
  if (const auto* s = std::get_if<ScalarValue>(&v)) return s->value;
  if (const auto* f = std::get_if<FrameValue>(&v)) return {{"curvature", f->curvature}, {"torsion", f->torsion}};
  if (const auto* k = std::get_if<CurvaturesValue>(&v))
    return {{"k1", k->k1}, {"k2", k->k2}, {"gaussian", k->gaussian}, {"mean", k->mean}};
  if (const auto* c = std::get_if<CircleValue>(&v)) return {{"radius", c->radius}};
  if (const auto* s = std::get_if<SphereValue>(&v)) return {{"radius", s->radius}};
  return nullptr;
}

/// The binary frame of a curve, surface or solid; nullopt for other values.
std::optional<std::string> geometry_frame(const std::string& id, uint32_t rev, const Value& v,
                                          const DrawingOptions& o) {
  if (std::holds_alternative<LineValue>(v)) return std::nullopt;  // drawn as a segment
  if (const CurvePtr curve = as_curve(v)) {
    const auto samples = sim::render::sample_curve(*curve, o.curve_tolerance);
    detail::GeometryFrameWriter w(id, rev);
    w.add_polyline(samples.points, samples.closed);
    return w.finish();
  }
  if (has_mesh(v)) {
    detail::GeometryFrameWriter w(id, rev);
    w.add_mesh(mesh_of_value(v, o.relative_deflection, o.min_deflection));
    return w.finish();
  }
  return std::nullopt;
}

}  // namespace

ObjectDrawing draw_object(const ObjectView& object, uint32_t rev, const DrawingOptions& o) {
  const Definition& def = object.definition;
  const Evaluation& ev = object.evaluation;
  ObjectDrawing out;
  ordered_json& m = out.meta;
  m["type"] = "object";
  m["id"] = def.id;
  m["rev"] = rev;
  m["op"] = def.op ? def.op->name : "";
  m["kind"] = std::string(kind_name(ev.kind));
  m["user"] = def.attributes.user;
  m["color"] = interaction::display_color(def.attributes);
  m["layer"] = def.attributes.layer;
  m["visible"] = def.attributes.visible;
  m["defined"] = ev.defined();
  m["reason"] = ev.defined() ? "" : ev.reason;
  m["value"] = nullptr;
  m["draw"] = nullptr;
  if (!ev.defined() || !is_finite(*ev.value)) return out;
  m["value"] = value_summary(*ev.value);
  try {
    ordered_json draw = closed_form_draw(*ev.value, o);
    if (draw.is_null()) {
      out.geometry = geometry_frame(def.id, rev, *ev.value, o);
      if (out.geometry) draw = {{"binary", true}};
    }
    m["draw"] = std::move(draw);
  } catch (const Error& e) {
    // Degenerate geometry (a curve that cannot be sampled, a mesher failure):
    // the object exists but is not drawn, and the client says why.
    out.geometry.reset();
    m["draw"] = nullptr;
    m["reason"] = std::string("cannot be drawn: ") + e.what();
  } catch (...) {
    // OpenCASCADE's own exceptions from evaluating a curve: the same.
    out.geometry.reset();
    m["draw"] = nullptr;
    m["reason"] = "cannot be drawn: the geometry kernel failed on it";
  }
  return out;
}

}  // namespace c3d::classroom
