#pragma once
// Exact points and derivatives of the intersection curve of two parametric
// surfaces S1(u1, v1) and S2(u2, v2).
//
// OpenCASCADE gives the intersection curve only as an approximating spline,
// whose derivatives are not those of the true curve (its curvature and torsion
// can be off in the third digit). Here the spline serves only as a seed: a
// point of the true curve is found by Newton's method on the exact surface
// equations, and its derivatives by implicit differentiation of those
// equations, order by order, from the surfaces' exact partial derivatives.
// No difference quotients anywhere.
//
// Unknowns are the four surface parameters q = (u1, v1, u2, v2); three
// equations say S1(u1, v1) = S2(u2, v2), a fourth picks one point of the curve
// (nearest to a point, in a plane, or in the normal plane of the seed).
#include <optional>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/surface_geometry.h"
#include "c3d/core/vec.h"

namespace c3d {

/// A point of S1 and S2: S1(uv1) = S2(uv2).
struct IntersectionParameters {
  Vec2 uv1, uv2;
};

/// The point of the intersection curve locally nearest to q: Newton on
/// S1(a) - S2(b) = 0 and (S1(a) - q) . (N1 x N2) = 0 from `guess`, with the
/// exact Jacobian (second derivatives of the surfaces) and a halving line
/// search. Converges to about 1e-15 relative to the model size; at most 50
/// iterations. A periodic parameter is wrapped into its range; a bounded,
/// non-periodic parameter is clamped to its bounds (so a solution beyond a
/// boundary is not found). Returns nullopt when Newton does not converge, when
/// the surfaces are tangent where it ends (sin of the angle between the
/// normals <= 1e-7: Newton creeps towards a tangential contact only linearly
/// and stops where the angle is still ~1e-8, so smaller angles cannot be told
/// from tangency), or when the nearest-point condition is degenerate (q at a
/// centre of curvature of the curve).
std::optional<IntersectionParameters> refine_intersection_nearest(const SurfaceGeometry& s1,
                                                                  const SurfaceGeometry& s2,
                                                                  const Vec3& q,
                                                                  IntersectionParameters guess);

/// As refine_intersection_nearest, with the fourth equation
/// (S1(a) - plane_point) . plane_normal = 0: the point where the curve crosses
/// the plane. nullopt also when the plane contains the curve's tangent where
/// Newton ends (the 4x4 system is numerically singular there).
/// plane_normal need not be unit; it must not be zero.
std::optional<IntersectionParameters> refine_intersection_in_plane(const SurfaceGeometry& s1,
                                                                   const SurfaceGeometry& s2,
                                                                   const Vec3& plane_point,
                                                                   const Vec3& plane_normal,
                                                                   IntersectionParameters guess);

/// A seed curve c(t) near the intersection curve (for instance OpenCASCADE's
/// approximating spline) at one parameter t: position and first four
/// derivatives (metres, metres per unit t, ...).
struct SeedJet {
  Vec3 p, d1, d2, d3, d4;
};

/// Jet (point and first three derivatives) of the intersection curve x(t),
/// defined as the point of S1 n S2 in the normal plane of the seed at t:
/// (x(t) - c(t)) . c'(t) = 0. Derivatives are with respect to the seed's
/// parameter t. `at` must be that point at t (S1(at.uv1) = S2(at.uv2), in the
/// seed's normal plane), e.g. from refine_intersection_in_plane with the plane
/// (seed.p, seed.d1).
///
/// Each order k = 1..3 solves the same 4x4 system A q^(k) = r_k,
///   A = [ S1_u  S1_v  -S2_u  -S2_v ]   (3 rows)
///       [ c'.S1_u  c'.S1_v  0  0 ]     (1 row),
/// r_k collecting the lower orders (Faa di Bruno:
/// x'' = S_ij a_i' a_j' + S_i a_i'', x''' = S_ijk a_i' a_j' a_k' +
/// 3 S_ij a_i'' a_j' + S_i a_i''', and the derivatives of
/// h(t) = (x - c) . c', which bring in c'' to c'''').
///
/// Throws Undefined where the surfaces touch (sin of the angle between their
/// normals <= 1e-10, or A numerically singular), where a surface is singular,
/// and where the seed's normal plane contains the curve's tangent (the seed
/// crosses the curve at a right angle). Throws InputRejected if `at` is not an
/// intersection point (gap above 1e-6 of the local size).
CurveJet compute_intersection_jet(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                                  const IntersectionParameters& at, const SeedJet& seed);

/// The same with the straight seed c(t) = x0 + t T through the point x0 itself,
/// T = unit(N1 x N2) flipped to agree with tangent_hint (T . hint >= 0; a zero
/// hint leaves T as N1 x N2). Then t is the arc length to first order
/// (|x'| = 1 at the point) and x' points along T.
CurveJet compute_intersection_jet(const SurfaceGeometry& s1, const SurfaceGeometry& s2,
                                  const IntersectionParameters& at, const Vec3& tangent_hint);

}  // namespace c3d
