#include "ops/surface_point_inputs.h"

#include "ops/geometry_checks.h"
#include "ops/on_object.h"

namespace c3d::ops {

SurfaceJet jet_at_point(const BuildInputs& in) {
  const SurfacePoint sp = locate_on_surface(in.ref("surface"), point_of(in.ref("point")),
                                            in.ref_id("point"), in.ref_id("surface"));
  return sp.surface->jet(sp.uv.x(), sp.uv.y());
}

Vec3 direction_at(const BuildInputs& in, const Vec3& p) {
  const Value& d = in.ref("direction");
  if (auto* l = std::get_if<LineValue>(&d)) return l->direction;
  const CurvePtr c = as_curve(d);
  double distance = 0;
  const CurveJet j = c->jet_near(p, distance);
  BBox box = c->cached_bbox();
  box.add(p);
  if (!(distance <= on_object_tolerance(box)))
    throw InputRejected("the curve '" + in.ref_id("direction") + "' does not pass through '" +
                        in.ref_id("point") + "'");
  return j.d1;
}

}  // namespace c3d::ops
