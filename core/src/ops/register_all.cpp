#include "ops/register_ops.h"

namespace c3d::ops {

void register_all(OperationRegistry& r) {
  register_point_ops(r);
  register_line_plane_ops(r);
  register_conic_solid_ops(r);
  register_curve_surface_ops(r);
  register_intersection_ops(r);
  register_sweep_ops(r);
  register_solid_ops(r);
  register_curve_diffgeo_ops(r);
  register_surface_diffgeo_ops(r);
  register_surface_curvature_ops(r);
  register_measurement_ops(r);
  register_locus_ops(r);
}

}  // namespace c3d::ops
