#pragma once
// Differential geometry of a space curve at one point, computed exactly from
// the curve's jet (position and first three derivatives with respect to its
// own parameter t). Nothing here differences positions: every quantity is a
// closed-form expression in x', x'', x''', so it is as accurate as the jet.
//
// Every result is independent of the parametrization (a regular change of
// parameter t -> s(t) gives the same numbers, up to the sign of the tangent
// and binormal when the direction of travel is reversed).
//
// Degenerate points throw c3d::Undefined with a sentence saying why:
//  * singular point: x' = 0, so no tangent (and nothing else) exists;
//  * straight point: the curvature is 0, so normal, binormal, torsion, centre
//    and radius of curvature do not exist;
//  * planar point: the torsion is 0, so the osculating sphere (and its
//    centre, the Meusnier point) does not exist.
//
// The straight and planar tests are relative, hence invariant under scaling
// of the model and of the parameter:
//  * straight when |x' x x''| <= 1e-12 |x'| |x''| (in particular x'' = 0):
//    the sine of the angle between x' and x'' is below 1e-12, which is what
//    rounding leaves of an exactly straight curve;
//  * planar (given curvature) when |det(x', x'', x''')| <= 1e-12 |x'| |x''|
//    |x'''| (in particular x''' = 0): the triple product is at the rounding
//    noise of its own factors.
// At a planar point the torsion is reported as exactly 0.0 (it is defined and
// zero there, e.g. everywhere on an ellipse), not as undefined.
#include "c3d/core/curve_geometry.h"
#include "c3d/core/vec.h"

namespace c3d {

/// The Frenet frame of a curve at a point and the two scalar invariants there.
/// tangent, normal and binormal are unit vectors forming a right-handed
/// orthonormal frame: binormal = tangent x normal. The tangent points in the
/// direction of increasing parameter; the normal points towards the centre of
/// curvature. curvature is in 1/m, torsion in 1/m.
struct CurveFrame {
  Vec3 origin, tangent, normal, binormal;
  double curvature, torsion;
};

/// Curvature kappa = |x' x x''| / |x'|^3 in 1/m. Returns exactly 0.0 at a
/// straight point (see the header comment for the tolerance). Throws Undefined
/// at a singular point (x' = 0), where no tangent exists.
double compute_curvature(const CurveJet& jet);

/// Torsion tau = det(x', x'', x''') / |x' x x''|^2 in 1/m; positive for a
/// right-handed helix. Returns exactly 0.0 at a planar point. Throws Undefined
/// where the curvature is 0 (the osculating plane, whose turning the torsion
/// measures, does not exist there).
double compute_torsion(const CurveJet& jet);

/// The Frenet frame at the point, with curvature and torsion. Throws Undefined
/// where the curvature is 0 (no normal) or at a singular point.
CurveFrame compute_frenet_frame(const CurveJet& jet);

/// Centre of the osculating circle, x + rho n with rho = 1/kappa (metres).
/// Throws Undefined where the curvature is 0.
Vec3 compute_curvature_center(const CurveJet& jet);

/// Radius of curvature rho = 1/kappa in metres. Throws Undefined where the
/// curvature is 0 (the radius would be infinite).
double compute_curvature_radius(const CurveJet& jet);

/// rho' = d rho / ds, the derivative of the radius of curvature with respect to
/// arc length (dimensionless). Exact: d kappa / dt is the analytic derivative
/// of |x' x x''| / |x'|^3, which needs x''' (d/dt (x' x x'') = x' x x'''), then
/// d/ds = (1/|x'|) d/dt and rho' = -kappa_s / kappa^2. Throws Undefined where
/// the curvature is 0.
double compute_radius_derivative(const CurveJet& jet);

/// The Meusnier point: centre of the osculating sphere (the sphere touching
/// the curve to third order), x + rho n + (rho' / tau) b, rho' = d rho / ds.
/// For a helix rho' = 0 and it is the centre of curvature. Throws Undefined
/// where the curvature is 0 and where the torsion is 0 (a planar point: the
/// spheres through the osculating circle have no distinguished member, or none
/// touches to third order).
Vec3 compute_meusnier_point(const CurveJet& jet);

/// Radius of the osculating sphere, sqrt(rho^2 + (rho'/tau)^2) in metres, the
/// distance from the point to the Meusnier point. Undefined where the Meusnier
/// point is.
double compute_osculating_sphere_radius(const CurveJet& jet);

}  // namespace c3d
