// Differential geometry of surfaces: principal curvatures, the surface frame
// and the Meusnier sphere, from exact partial derivatives.
#include "c3d/core/build_inputs.h"
#include "c3d/core/surface_differential_geometry.h"
#include "ops/field_specs.h"
#include "ops/register_ops.h"
#include "ops/surface_point_inputs.h"

namespace c3d::ops {

namespace {

Value build_principal_curvatures(const BuildInputs& in) {
  const PrincipalCurvatures pc = compute_principal_curvatures(jet_at_point(in));
  return CurvaturesValue{pc.point, pc.k1, pc.k2, pc.dir1, pc.dir2, pc.normal, pc.gaussian, pc.mean,
                         pc.classification};
}

Value build_surface_frame(const BuildInputs& in) {
  const SurfaceFrame f = compute_surface_frame(jet_at_point(in));
  return FrameValue{f.origin, f.tangent, f.normal, f.binormal, 0.0, 0.0};
}

Value build_meusnier_sphere(const BuildInputs& in) {
  const SurfaceJet j = jet_at_point(in);
  const MeusnierSphere m = compute_meusnier_sphere(j, direction_at(in, j.p));
  return SphereValue{m.center, m.radius};
}

const KindSet kDirections = KindSet{Kind::Line} | kCurveKinds;

}  // namespace

void register_surface_diffgeo_ops(OperationRegistry& r) {
  r.add({.name = "principal_curvatures", .menu = Menu::Diffgeo, .result = Kind::Curvatures,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface")},
         .build = build_principal_curvatures,
         .help = "Principal curvatures k1 >= k2 and directions, Gaussian and mean curvature."});
  r.add({.name = "surface_frame", .menu = Menu::Diffgeo, .result = Kind::Frame,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface")},
         .build = build_surface_frame,
         .help = "Frame x_u/|x_u|, N, N x tangent at a surface point."});
  r.add({.name = "meusnier_sphere", .title = "Meusnier sphere", .menu = Menu::Diffgeo, .result = Kind::Sphere,
         .fields = {ref("surface", kSurfaceKinds), ref("point", kPoint, "a point on the surface"),
                    ref("direction", kDirections, "a tangent line or a curve through the point")},
         .build = build_meusnier_sphere,
         .help = "Sphere holding the curvature circles of all surface curves with this tangent."});
}

}  // namespace c3d::ops
