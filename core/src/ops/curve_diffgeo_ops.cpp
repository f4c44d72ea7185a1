// Differential geometry of curves: Frenet frame, curvature centre, circle and
// planes, Meusnier point, osculating sphere, curvature and torsion — all from
// the curve's exact derivatives at the given point.
#include "c3d/core/build_inputs.h"
#include "c3d/core/curve_differential_geometry.h"
#include "ops/field_specs.h"
#include "ops/geometry_checks.h"
#include "ops/on_object.h"
#include "ops/register_ops.h"

namespace c3d::ops {

namespace {

/// The curve's jet at the given point; rejects a point that is not on it.
CurveJet jet_at_point(const BuildInputs& in) {
  const CurvePtr c = as_curve(in.ref("curve"));
  const Vec3 p = point_of(in.ref("point"));
  double distance = 0;
  const CurveJet j = c->jet_near(p, distance);
  BBox box = c->is_unbounded() ? BBox{} : c->cached_bbox();
  box.add(p);
  if (!(distance <= on_object_tolerance(box)))
    parameter_on_curve(*c, p, in.ref_id("point"), in.ref_id("curve"));  // throws the message
  return j;
}

Value build_frenet_frame(const BuildInputs& in) {
  const CurveFrame f = compute_frenet_frame(jet_at_point(in));
  return FrameValue{f.origin, f.tangent, f.normal, f.binormal, f.curvature, f.torsion};
}

Value build_curvature_center(const BuildInputs& in) {
  return PointValue{compute_curvature_center(jet_at_point(in))};
}

Value build_curvature_circle(const BuildInputs& in) {
  const CurveFrame f = compute_frenet_frame(jet_at_point(in));
  const double rho = 1.0 / f.curvature;
  // Starts at the curve point and runs along the tangent (counter-clockwise about b).
  return CircleValue{f.origin + rho * f.normal, f.binormal, -f.normal, rho};
}

Value build_curvature_plane(const BuildInputs& in) {
  const CurveFrame f = compute_frenet_frame(jet_at_point(in));
  return PlaneValue{f.origin, f.binormal};
}

Value build_normal_plane(const BuildInputs& in) {
  const CurveJet j = jet_at_point(in);
  return PlaneValue{j.p, unit(j.d1, "the curve is singular here (zero velocity), so it has no "
                                    "tangent and no normal plane")};
}

Value build_rectifying_plane(const BuildInputs& in) {
  const CurveFrame f = compute_frenet_frame(jet_at_point(in));
  return PlaneValue{f.origin, f.normal};
}

Value build_curvature_axis(const BuildInputs& in) {
  const CurveFrame f = compute_frenet_frame(jet_at_point(in));
  return LineValue{f.origin + f.normal / f.curvature, f.binormal, {}};
}

Value build_meusnier_point(const BuildInputs& in) {
  return PointValue{compute_meusnier_point(jet_at_point(in))};
}

Value build_osculating_sphere(const BuildInputs& in) {
  const CurveJet j = jet_at_point(in);
  return SphereValue{compute_meusnier_point(j), compute_osculating_sphere_radius(j)};
}

Value build_curvature(const BuildInputs& in) { return ScalarValue{compute_curvature(jet_at_point(in))}; }
Value build_torsion(const BuildInputs& in) { return ScalarValue{compute_torsion(jet_at_point(in))}; }
Value build_curvature_radius(const BuildInputs& in) {
  return ScalarValue{compute_curvature_radius(jet_at_point(in))};
}

}  // namespace

void register_curve_diffgeo_ops(OperationRegistry& r) {
  struct Entry {
    const char* name;
    const char* title;  // "" : made from the name
    Kind result;
    Builder build;
    const char* help;
  };
  const Entry entries[] = {
      {"frenet_frame", "Frenet frame", Kind::Frame, build_frenet_frame,
       "Frenet frame: tangent, normal, binormal, curvature and torsion at the point."},
      {"curvature_center", "curvature centre", Kind::Point, build_curvature_center, "Centre of curvature x + rho n."},
      {"curvature_circle", "", Kind::Circle, build_curvature_circle,
       "Osculating circle: centre x + rho n, radius rho, in the osculating plane."},
      {"curvature_plane", "curvature (osculating) plane", Kind::Plane, build_curvature_plane,
       "Osculating plane through the point, spanned by t and n."},
      {"normal_plane", "", Kind::Plane, build_normal_plane, "Plane through the point with normal t."},
      {"rectifying_plane", "", Kind::Plane, build_rectifying_plane,
       "Plane through the point with normal n."},
      {"curvature_axis", "", Kind::Line, build_curvature_axis,
       "Line through the curvature centre along the binormal."},
      {"meusnier_point", "Meusnier point (centre of the osculating sphere)", Kind::Point, build_meusnier_point,
       "Centre of the osculating sphere x + rho n + (rho'/tau) b."},
      {"osculating_sphere", "", Kind::Sphere, build_osculating_sphere,
       "Sphere of curvature: centre the Meusnier point, through the curve point."},
      {"curvature", "", Kind::Scalar, build_curvature, "Curvature kappa (1/m)."},
      {"torsion", "", Kind::Scalar, build_torsion, "Torsion tau (1/m), positive for right-handed."},
      {"curvature_radius", "radius of curvature", Kind::Scalar, build_curvature_radius, "Radius of curvature rho (m)."},
  };
  for (const Entry& e : entries)
    r.add({.name = e.name, .title = e.title, .menu = Menu::Diffgeo, .result = e.result,
           .fields = {ref("curve", kCurveKinds, "a curve"),
                      ref("point", kPoint, "a point on the curve")},
           .build = e.build, .help = e.help});
}

}  // namespace c3d::ops
