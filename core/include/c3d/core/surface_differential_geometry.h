#pragma once
// Differential geometry of a parametric surface at one point, computed exactly
// from the surface's jet (partial derivatives up to the second order are
// used). No difference quotients.
//
// Orientation: every signed quantity follows the surface's own normal
// N = x_u x x_v / |x_u x x_v|. A normal curvature is positive when the surface
// bends towards N (a sphere with outward N has k1 = k2 = -1/R).
//
// Method: with e1 = x_u/|x_u| and e2 = N x e1 (an orthonormal tangent basis,
// which is the Cholesky factorization of the first fundamental form), the
// shape operator is the symmetric 2x2 matrix S_ij = II(f_i, f_j), f_i the
// parameter vectors mapping to e_i. Its eigen-decomposition is done in closed
// form (mean = trace/2, half-gap = hypot, principal angle = atan2/2), so
// spheres, cylinders, saddles and helicoids come out to rounding.
//
// A point where x_u and x_v are parallel or zero (|x_u x x_v| <= 1e-12 |x_u|
// |x_v|, e.g. the pole of a sphere in latitude/longitude) is singular: its
// normal is undefined and every function here throws c3d::Undefined there.
#include <string>

#include "c3d/core/surface_geometry.h"
#include "c3d/core/vec.h"

namespace c3d {

/// Unit normal N = x_u x x_v / |x_u x x_v|. Throws Undefined at a singular
/// point.
Vec3 compute_surface_normal(const SurfaceJet& jet);

/// Principal curvatures and directions at a surface point.
///
/// k1 >= k2 (1/m), signed with respect to `normal` (see the header comment).
/// gaussian = k1 k2 (1/m^2), mean = (k1 + k2)/2 (1/m). dir1 and dir2 are unit
/// tangent vectors along which the normal curvature is k1 and k2, with
/// dir2 = normal x dir1; where the directions are not determined (umbilic and
/// planar points) dir1 = x_u/|x_u|.
///
/// classification is one of "planar", "umbilic", "parabolic", "elliptic",
/// "hyperbolic", decided in that order with the tolerance
///   zero = max(1e-9 (|k1| + |k2|), min(1e-12 kscale, 1e-6 / m)),
///   kscale = |x_uu|/|x_u|^2 + |x_uv|/(|x_u| |x_v|) + |x_vv|/|x_v|^2,
/// where kscale is the size of the second derivatives in curvature units (it
/// bounds the rounding error of the curvatures, so a plane in any
/// parametrization counts as planar, and it scales as 1/length like the
/// curvatures). kscale grows without bound near a pole of the parametrization
/// (a sphere's), where the curvatures stay exact; so its term never exceeds
/// 1e-6 per metre, a radius of 1000 km. A curvature counts as 0 when |k| <= zero:
///   planar: both 0; umbilic: k1 - k2 <= zero; parabolic: exactly one is 0;
///   else elliptic when gaussian > 0, hyperbolic when gaussian < 0.
struct PrincipalCurvatures {
  Vec3 point, normal, dir1, dir2;
  double k1, k2, gaussian, mean;
  std::string classification;
};

/// Principal curvatures from the first and second fundamental forms. Throws
/// Undefined at a singular point.
PrincipalCurvatures compute_principal_curvatures(const SurfaceJet& jet);

/// Normal curvature II(w, w) / I(w, w) (1/m, signed with N) in the tangent
/// direction given as a 3D vector (any length). Throws InputRejected if the
/// direction is zero or not tangent (|direction . N| > 1e-7 |direction|), and
/// Undefined at a singular point.
double compute_normal_curvature(const SurfaceJet& jet, const Vec3& tangent_direction);

/// The Meusnier sphere of a tangent direction: centre x + N / kappa_n, radius
/// 1/|kappa_n| (metres), kappa_n the normal curvature in that direction. It
/// holds the curvature circles of all surface curves with that tangent.
struct MeusnierSphere {
  Vec3 center;
  double radius;
};

/// Throws InputRejected for a direction that is zero or not tangent (as
/// compute_normal_curvature), Undefined at a singular point and where the
/// normal curvature is 0 (an asymptotic direction: the sphere degenerates to
/// the tangent plane). The normal curvature counts as 0 at the classification
/// tolerance of PrincipalCurvatures.
MeusnierSphere compute_meusnier_sphere(const SurfaceJet& jet, const Vec3& tangent_direction);

/// Surface frame of construction.md: tangent = x_u/|x_u|, normal = N,
/// binormal = N x tangent; orthonormal, with (tangent, binormal, normal)
/// right-handed (so, in the order tangent, normal, binormal, left-handed:
/// that is what binormal = N x tangent means).
struct SurfaceFrame {
  Vec3 origin, tangent, normal, binormal;
};

/// Throws Undefined at a singular point.
SurfaceFrame compute_surface_frame(const SurfaceJet& jet);

}  // namespace c3d
