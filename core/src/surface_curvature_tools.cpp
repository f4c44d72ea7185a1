#include "c3d/core/surface_curvature_tools.h"

#include <cmath>
#include <memory>

#include "c3d/core/errors.h"
#include "geometry/osculating_paraboloid.h"

namespace c3d {

namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputRejected(std::string(what) + " must be a positive number");
}

}  // namespace

DupinIndicatrix compute_dupin_indicatrix(const SurfaceJet& jet, double scale) {
  require_positive(scale, "the indicatrix's scale");
  PrincipalCurvatures pc = compute_principal_curvatures(jet);
  if (pc.classification == "planar")
    throw Undefined("the point is planar (both principal curvatures are 0), so the conics "
                    "k1 x^2 + k2 y^2 = +-1 have no points: the indicatrix lies at infinity");
  return DupinIndicatrix{std::move(pc), scale};
}

std::array<Vec3, 2> compute_asymptotic_directions(const SurfaceJet& jet) {
  const PrincipalCurvatures pc = compute_principal_curvatures(jet);
  const std::string& c = pc.classification;
  if (c == "planar")
    throw Undefined("the point is planar: the normal curvature is 0 in every direction, so no "
                    "two directions are the asymptotic ones");
  if (c == "parabolic")
    throw Undefined("the point is parabolic: the two asymptotic directions coincide (the "
                    "principal direction of curvature 0)");
  if (c != "hyperbolic")
    throw Undefined("the point is " + c + " (Gaussian curvature > 0): the normal curvature "
                    "never vanishes, so there are no asymptotic directions");
  // k1 cos^2 t + k2 sin^2 t = 0 with k1 > 0 > k2.
  const double gap = pc.k1 - pc.k2;
  const double cos_t = std::sqrt(-pc.k2 / gap), sin_t = std::sqrt(pc.k1 / gap);
  return {(cos_t * pc.dir1 + sin_t * pc.dir2).normalized(),
          (cos_t * pc.dir1 - sin_t * pc.dir2).normalized()};
}

NormalSectionPlane compute_normal_section_plane(const SurfaceJet& jet, const Vec3& tangent_direction) {
  (void)compute_normal_curvature(jet, tangent_direction);  // rejects a zero or non-tangent direction
  const Vec3 n = compute_surface_normal(jet);
  return NormalSectionPlane{jet.p, n.cross(tangent_direction).normalized()};
}

SurfacePtr make_osculating_paraboloid(const SurfaceJet& jet, double half_size) {
  require_positive(half_size, "the paraboloid's scale");
  const PrincipalCurvatures pc = compute_principal_curvatures(jet);
  return std::make_shared<OsculatingParaboloid>(pc.point, pc.dir1, pc.dir2, pc.normal, pc.k1, pc.k2,
                                                half_size);
}

}  // namespace c3d
