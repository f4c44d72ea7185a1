#include "ops/on_object.h"

#include <sstream>

#include "c3d/core/errors.h"

namespace c3d::ops {

namespace {
std::string metres(double d) {
  std::ostringstream s;
  s.precision(3);
  s << d;
  return s.str();
}
}  // namespace

double on_object_tolerance(const BBox& box) { return 1e-7 * std::max(1.0, box.diagonal()); }

double parameter_on_curve(const CurveGeometry& c, const Vec3& p, const std::string& point_id,
                          const std::string& curve_id) {
  const double t = c.nearest_parameter(p);
  const double d = (c.point(t) - p).norm();
  BBox box = c.is_unbounded() ? BBox{} : c.cached_bbox();
  box.add(p);
  if (!(d <= on_object_tolerance(box)))
    throw InputRejected("point '" + point_id + "' is not on the curve '" + curve_id + "' (it is " +
                        metres(d) + " m away)");
  return t;
}

SurfacePoint locate_on_surface(const Value& surface, const Vec3& p, const std::string& point_id,
                               const std::string& surface_id) {
  SurfacePoint out;
  if (auto* solid = std::get_if<SolidValue>(&surface))
    out.surface = solid->solid->faces()[solid->solid->nearest_face(p)];
  else
    out.surface = as_surface(surface);
  out.uv = out.surface->nearest_uv(p);
  const double d = (out.surface->point(out.uv.x(), out.uv.y()) - p).norm();
  BBox box;
  box.add(p);
  if (!out.surface->is_unbounded()) box.add(out.surface->bbox());
  if (!(d <= on_object_tolerance(box)))
    throw InputRejected("point '" + point_id + "' is not on the surface '" + surface_id +
                        "' (it is " + metres(d) + " m away)");
  return out;
}

}  // namespace c3d::ops
