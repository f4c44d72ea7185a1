#include "geometry/analytic_surfaces.h"

#include <cmath>

#include <Geom_Plane.hxx>
#include <Geom_SphericalSurface.hxx>
#include <gp_Ax3.hxx>

#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/occt_convert.h"

namespace c3d {

PlaneSurface::PlaneSurface(const PlaneValue& p) : p_(p) {
  gp_Ax3 ax(to_gp_pnt(p.point), to_gp_dir(p.normal));
  x_ = to_vec3(ax.XDirection());
  y_ = to_vec3(ax.YDirection());
}
SurfaceJet PlaneSurface::jet(double u, double v) const {
  const Vec3 z = Vec3::Zero();
  return {p_.point + u * x_ + v * y_, x_, y_, z, z, z, z, z, z, z};
}
Vec2 PlaneSurface::nearest_uv(const Vec3& q) const {
  const Vec3 d = q - p_.point;
  return {d.dot(x_), d.dot(y_)};
}
double PlaneSurface::area() const { throw Undefined("a plane is unbounded, so it has no area"); }
BBox PlaneSurface::bbox() const {
  BBox b;
  b.add(p_.point);
  return b;
}
opencascade::handle<Geom_Surface> PlaneSurface::to_occt() const {
  return new Geom_Plane(gp_Ax3(to_gp_pnt(p_.point), to_gp_dir(p_.normal), to_gp_dir(x_)));
}
void PlaneSurface::append_canonical(std::string& out) const {
  out += "plane ";
  canonical::append(out, p_.point);
  canonical::append(out, p_.normal);
}

ParameterBounds SphereSurface::bounds() const { return {0, 2 * M_PI, -M_PI / 2, M_PI / 2}; }
SurfaceJet SphereSurface::jet(double u, double v) const {
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const double r = s_.radius;
  SurfaceJet j;
  j.p = s_.center + r * Vec3(cv * cu, cv * su, sv);
  j.du = r * Vec3(-cv * su, cv * cu, 0);
  j.dv = r * Vec3(-sv * cu, -sv * su, cv);
  j.duu = r * Vec3(-cv * cu, -cv * su, 0);
  j.duv = r * Vec3(sv * su, -sv * cu, 0);
  j.dvv = r * Vec3(-cv * cu, -cv * su, -sv);
  j.duuu = r * Vec3(cv * su, -cv * cu, 0);
  j.duuv = r * Vec3(sv * cu, sv * su, 0);
  j.duvv = r * Vec3(cv * su, -cv * cu, 0);
  j.dvvv = r * Vec3(sv * cu, sv * su, -cv);
  return j;
}
Vec2 SphereSurface::nearest_uv(const Vec3& q) const {
  const Vec3 d = q - s_.center;
  const double rho = std::hypot(d.x(), d.y());
  double u = (rho == 0) ? 0.0 : std::atan2(d.y(), d.x());
  if (u < 0) u += 2 * M_PI;
  const double v = (rho == 0 && d.z() == 0) ? 0.0 : std::atan2(d.z(), rho);
  return {u, v};
}
double SphereSurface::area() const { return 4 * M_PI * s_.radius * s_.radius; }
BBox SphereSurface::bbox() const {
  BBox b;
  b.add(s_.center - Vec3::Constant(s_.radius));
  b.add(s_.center + Vec3::Constant(s_.radius));
  return b;
}
opencascade::handle<Geom_Surface> SphereSurface::to_occt() const {
  return new Geom_SphericalSurface(gp_Ax3(to_gp_pnt(s_.center), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)),
                                   s_.radius);
}
void SphereSurface::append_canonical(std::string& out) const {
  out += "sphere ";
  canonical::append(out, s_.center);
  canonical::append(out, s_.radius);
}

}  // namespace c3d
