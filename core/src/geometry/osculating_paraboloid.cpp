#include "geometry/osculating_paraboloid.h"

#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include "canonical.h"
#include "geometry/occt_convert.h"

namespace c3d {

OsculatingParaboloid::OsculatingParaboloid(const Vec3& origin, const Vec3& e1, const Vec3& e2,
                                           const Vec3& n, double k1, double k2, double h)
    : o_(origin), e1_(e1), e2_(e2), n_(n), k1_(k1), k2_(k2), h_(h) {}

SurfaceJet OsculatingParaboloid::jet(double u, double v) const {
  SurfaceJet j;
  j.p = o_ + u * e1_ + v * e2_ + 0.5 * (k1_ * u * u + k2_ * v * v) * n_;
  j.du = e1_ + k1_ * u * n_;
  j.dv = e2_ + k2_ * v * n_;
  j.duu = k1_ * n_;
  j.duv = Vec3::Zero();
  j.dvv = k2_ * n_;
  j.duuu = j.duuv = j.duvv = j.dvvv = Vec3::Zero();
  return j;
}

opencascade::handle<Geom_Surface> OsculatingParaboloid::to_occt() const {
  std::call_once(occt_once_, [this] {
    // Bernstein coefficients on [-h, h]: of u: -h, 0, h; of u^2: h^2, -h^2, h^2.
    const double lin[3] = {-h_, 0, h_}, sq[3] = {h_ * h_, -h_ * h_, h_ * h_};
    TColgp_Array2OfPnt poles(1, 3, 1, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        poles.SetValue(i + 1, j + 1,
                       to_gp_pnt(o_ + lin[i] * e1_ + lin[j] * e2_ + 0.5 * (k1_ * sq[i] + k2_ * sq[j]) * n_));
    TColStd_Array1OfReal knots(1, 2);
    knots.SetValue(1, -h_);
    knots.SetValue(2, h_);
    TColStd_Array1OfInteger mults(1, 2);
    mults.SetValue(1, 3);
    mults.SetValue(2, 3);
    occt_ = new Geom_BSplineSurface(poles, knots, knots, mults, mults, 2, 2);
  });
  return occt_;
}

void OsculatingParaboloid::append_canonical(std::string& out) const {
  out += "osculating_paraboloid ";
  canonical::append(out, o_);
  canonical::append(out, e1_);
  canonical::append(out, e2_);
  canonical::append(out, n_);
  canonical::append(out, k1_);
  canonical::append(out, k2_);
  canonical::append(out, h_);
}

}  // namespace c3d
