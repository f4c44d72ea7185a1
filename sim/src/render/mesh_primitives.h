#pragma once
// Internal: triangle meshes of the shapes the scene is built from (spheres,
// tubes along polylines, cones, discs, boxes) and the conversion of core's
// TriangleMesh. All in world coordinates, deterministic.
#include <vector>

#include <Eigen/Core>

#include "c3d/core/triangle_mesh.h"
#include "c3d/core/vec.h"
#include "c3d/sim/render/scene.h"

namespace c3d::sim::render::detail {

RenderMesh sphere_mesh(const Vec3& center, double radius, int slices = 24, int stacks = 12);
/// A tube of `radius` along the polyline (closed: the last point joins the
/// first), `sides` around, with parallel-transported frames so it never
/// twists; arc_length per vertex for dashes.
RenderMesh tube_mesh(const std::vector<Vec3>& path, double radius, int sides = 8, bool closed = false);
/// A cone from a base disc (centre `base`, radius) to `tip`, with its base cap.
RenderMesh cone_mesh(const Vec3& base, const Vec3& tip, double radius, int sides = 12);
/// An arrow: a tube from `from` to 80% of the way, a cone for the rest.
RenderMesh arrow_mesh(const Vec3& from, const Vec3& to, double radius, int sides = 10);
/// A flat disc (two-sided lighting in the shader).
RenderMesh disc_mesh(const Vec3& center, const Vec3& normal, double radius, int segments = 64);
/// A box of half extents along three unit axes.
RenderMesh box_mesh(const Vec3& center, const Vec3& x, const Vec3& y, const Vec3& z,
                    const Vec3& half_extents);
RenderMesh from_triangle_mesh(const TriangleMesh& mesh);
void append(RenderMesh& to, const RenderMesh& from);

/// Two unit vectors completing n (unit) to a right-handed frame.
void orthonormal_basis(const Vec3& n, Vec3& u, Vec3& v);

/// Segments (pairs of points) of a closed polygon or an open polyline.
void append_polyline(std::vector<Eigen::Vector3f>& segments, const std::vector<Vec3>& points,
                     bool closed);

}  // namespace c3d::sim::render::detail
