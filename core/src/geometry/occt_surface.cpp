#include "geometry/occt_surface.h"

#include <cmath>

#include <Geom_BSplineSurface.hxx>

#include "canonical.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"

namespace c3d {

OcctSurface::OcctSurface(opencascade::handle<Geom_Surface> surface, ParameterBounds b)
    : surface_(std::move(surface)), bounds_(b) {
  // A face trimmed to less than a full period is not periodic for our purposes.
  u_periodic_ = surface_->IsUPeriodic() &&
                std::abs((b.u1 - b.u0) - surface_->UPeriod()) < 1e-9;
  v_periodic_ = surface_->IsVPeriodic() &&
                std::abs((b.v1 - b.v0) - surface_->VPeriod()) < 1e-9;
}

OcctSurface::OcctSurface(opencascade::handle<Geom_Surface> surface)
    : OcctSurface(surface, [&] {
        ParameterBounds b;
        surface->Bounds(b.u0, b.u1, b.v0, b.v1);
        return b;
      }()) {}

SurfaceJet OcctSurface::jet(double u, double v) const {
  return detail::occt_guarded("the surface's derivatives", [&] {
    gp_Pnt p;
    gp_Vec du, dv, duu, dvv, duv, duuu, dvvv, duuv, duvv;
    surface_->D3(u, v, p, du, dv, duu, dvv, duv, duuu, dvvv, duuv, duvv);
    return SurfaceJet{to_vec3(p),    to_vec3(du),   to_vec3(dv),   to_vec3(duu),  to_vec3(duv),
                      to_vec3(dvv),  to_vec3(duuu), to_vec3(duuv), to_vec3(duvv), to_vec3(dvvv)};
  });
}

Vec3 OcctSurface::point(double u, double v) const {
  return detail::occt_guarded("the surface's point", [&] { return to_vec3(surface_->Value(u, v)); });
}

void OcctSurface::append_canonical(std::string& out) const {
  out += "occt_surface ";
  canonical::append(out, bounds_.u0);
  canonical::append(out, bounds_.u1);
  canonical::append(out, bounds_.v0);
  canonical::append(out, bounds_.v1);
  if (auto bs = opencascade::handle<Geom_BSplineSurface>::DownCast(surface_)) {
    for (int i = 1; i <= bs->NbUPoles(); ++i)
      for (int j = 1; j <= bs->NbVPoles(); ++j) {
        canonical::append(out, to_vec3(bs->Pole(i, j)));
        canonical::append(out, bs->Weight(i, j));
      }
    return;
  }
  SurfaceGeometry::append_canonical(out);
}

}  // namespace c3d
