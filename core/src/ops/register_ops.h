#pragma once
// Internal: each file of ops/ adds one group of operations to the registry.
#include "c3d/core/operation_registry.h"

namespace c3d::ops {

void register_point_ops(OperationRegistry& r);
void register_line_plane_ops(OperationRegistry& r);
void register_conic_solid_ops(OperationRegistry& r);
void register_curve_surface_ops(OperationRegistry& r);
void register_measurement_ops(OperationRegistry& r);
void register_curve_diffgeo_ops(OperationRegistry& r);
void register_surface_diffgeo_ops(OperationRegistry& r);
void register_surface_curvature_ops(OperationRegistry& r);
void register_sweep_ops(OperationRegistry& r);
void register_intersection_ops(OperationRegistry& r);
void register_solid_ops(OperationRegistry& r);
void register_locus_ops(OperationRegistry& r);

/// In menu order; the order is part of the PIP's layout.
void register_all(OperationRegistry& r);

}  // namespace c3d::ops
