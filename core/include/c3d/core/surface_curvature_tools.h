#pragma once
// Construct3D's surface curvature tools at one point of a parametric surface:
// the Dupin indicatrix, the asymptotic directions, the osculating paraboloid
// and the plane of a normal section. Everything comes from the exact principal
// curvatures (surface_differential_geometry.h), so it inherits their
// orientation: k1 >= k2 signed with the surface normal N, and the principal
// frame (dir1, dir2, N) right-handed.
//
// The principal frame of the tangent plane has x along dir1 and y along dir2;
// the normal curvature in the direction at angle t from dir1 is Euler's
// k1 cos^2 t + k2 sin^2 t.
#include <array>
#include <string>

#include "c3d/core/surface_differential_geometry.h"
#include "c3d/core/surface_geometry.h"
#include "c3d/core/vec.h"

namespace c3d {

/// The conics k1 x^2 + k2 y^2 = +-1 of the tangent plane in the principal
/// frame, every point multiplied by `scale` (metres per sqrt(metre)):
///   elliptic / umbilic: one ellipse of semi-axes scale / sqrt|k1| along dir1
///     and scale / sqrt|k2| along dir2 (a circle at an umbilic, where dir1 is
///     the surface's x_u direction, so the frame is fixed but the curve is not
///     affected by it);
///   hyperbolic: two conjugate hyperbolas (four branches), asymptotes along
///     the asymptotic directions;
///   parabolic: two lines parallel to the principal direction of curvature 0,
///     at distance scale / sqrt|k| on either side, k the other curvature.
struct DupinIndicatrix {
  PrincipalCurvatures curvatures;
  double scale;
};

/// Throws InputRejected for a scale that is not positive and finite, and
/// Undefined at a planar point (both curvatures 0: the conics lie at infinity)
/// and at a singular point.
DupinIndicatrix compute_dupin_indicatrix(const SurfaceJet& jet, double scale);

/// Unit tangent directions in which the normal curvature is 0,
/// cos t dir1 +- sin t dir2 with tan^2 t = -k1 / k2, in that order (+ first).
/// Defined at hyperbolic points only; throws Undefined elsewhere with the
/// reason (elliptic and umbilic: the normal curvature never vanishes;
/// parabolic: the two coincide with the principal direction of curvature 0;
/// planar: every direction is asymptotic).
std::array<Vec3, 2> compute_asymptotic_directions(const SurfaceJet& jet);

/// The plane of the normal section in a tangent direction: through the point,
/// spanned by the direction and N (its unit normal is N x direction,
/// normalized). Throws InputRejected for a direction that is zero or not
/// tangent (as compute_normal_curvature), Undefined at a singular point.
struct NormalSectionPlane {
  Vec3 point, normal;
};
NormalSectionPlane compute_normal_section_plane(const SurfaceJet& jet, const Vec3& tangent_direction);

/// The osculating paraboloid z = (k1 x^2 + k2 y^2) / 2 over the tangent plane
/// in the principal frame, as an exact parametric surface
///   p(u, v) = point + u dir1 + v dir2 + (k1 u^2 + k2 v^2) / 2 N
/// on |u|, |v| <= half_size (metres): a biquadratic polynomial patch, so its
/// OpenCASCADE form (a Bezier patch on the same parameters) is exact too.
/// It has second-order contact with the surface: the same point, normal and
/// principal curvatures. Throws InputRejected for a half_size that is not
/// positive and finite, Undefined at a singular point.
SurfacePtr make_osculating_paraboloid(const SurfaceJet& jet, double half_size);

}  // namespace c3d
