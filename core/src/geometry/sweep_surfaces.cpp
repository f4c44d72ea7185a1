#include "geometry/sweep_surfaces.h"

#include <cmath>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRep_Builder.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS_Compound.hxx>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"

namespace c3d {

namespace {
constexpr double kTwoPi = 2 * M_PI;
}

opencascade::handle<Geom_Surface> ApproximatedSurface::to_occt() const {
  std::call_once(once_, [this] {
    detail::occt_guarded("the sweep surface's approximation", [&] {
    const ParameterBounds b = bounds();
    const int nu = approximation_rows(), nv = approximation_columns();
    TColgp_Array2OfPnt pts(1, nu + 1, 1, nv + 1);
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j)
        pts.SetValue(i + 1, j + 1,
                     to_gp_pnt(point(b.u0 + (b.u1 - b.u0) * i / nu, b.v0 + (b.v1 - b.v0) * j / nv)));
    GeomAPI_PointsToBSplineSurface fit;
    fit.Interpolate(pts);
    if (!fit.IsDone()) throw Undefined("OpenCASCADE could not approximate the sweep surface");
    occt_ = fit.Surface();
    });
  });
  return occt_;
}

BBox ApproximatedSurface::bbox() const {
  // Exact points on a fine grid (64 x 64 cells): exact on the sampled points,
  // within the cells' second-order sag elsewhere.
  const ParameterBounds b = bounds();
  constexpr int n = 64;
  BBox box;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      box.add(point(b.u0 + (b.u1 - b.u0) * i / n, b.v0 + (b.v1 - b.v0) * j / n));
  return box;
}

TopoDS_Shape ApproximatedSurface::to_face() const {
  return detail::occt_guarded("the sweep surface's face", [&] {
    BRepBuilderAPI_MakeFace mk(to_occt(), 1e-7);
    if (!mk.IsDone()) throw Undefined("OpenCASCADE could not build a face of the sweep surface");
    return TopoDS_Shape(mk.Face());
  });
}

// ---- screw motion ----
Vec3 ScrewMotion::rotate(const Vec3& v, double s, int k) const {
  const Vec3 along = v.dot(axis) * axis, across = v - along, side = axis.cross(v);
  const double co = std::cos(s), si = std::sin(s);
  switch (k % 4) {
    case 0: return (k == 0 ? along : Vec3::Zero()) + co * across + si * side;
    case 1: return -si * across + co * side;
    case 2: return -co * across - si * side;
    default: return si * across - co * side;
  }
}

Vec3 ScrewMotion::apply(const Vec3& p, double s) const {
  return origin + rotate(p - origin, s) + parameter * s * axis;
}

// ---- helical sweep ----
HelicalSweepSurface::HelicalSweepSurface(CurvePtr profile, ScrewMotion motion, double angle)
    : profile_(std::move(profile)), motion_(motion), angle_(angle) {}

ParameterBounds HelicalSweepSurface::bounds() const {
  return {profile_->first_parameter(), profile_->last_parameter(), 0, angle_};
}

bool HelicalSweepSurface::is_v_periodic() const {
  return motion_.parameter == 0 && std::abs(angle_ - kTwoPi) < 1e-15;
}

SurfaceJet HelicalSweepSurface::jet(double u, double s) const {
  const CurveJet c = profile_->jet(u);
  const Vec3 w = c.p - motion_.origin;
  const Vec3& a = motion_.axis;
  const double h = motion_.parameter;
  SurfaceJet j;
  j.p = motion_.apply(c.p, s);
  j.du = motion_.rotate(c.d1, s);
  j.duu = motion_.rotate(c.d2, s);
  j.duuu = motion_.rotate(c.d3, s);
  j.dv = motion_.rotate(w, s, 1) + h * a;
  j.dvv = motion_.rotate(w, s, 2);
  j.dvvv = motion_.rotate(w, s, 3);
  j.duv = motion_.rotate(c.d1, s, 1);
  j.duuv = motion_.rotate(c.d2, s, 1);
  j.duvv = motion_.rotate(c.d1, s, 2);
  return j;
}

int HelicalSweepSurface::approximation_columns() const {
  return 8 + static_cast<int>(std::ceil(std::abs(angle_) / kTwoPi * 24));
}

void HelicalSweepSurface::append_canonical(std::string& out) const {
  out += "helical_sweep ";
  canonical::append(out, motion_.origin);
  canonical::append(out, motion_.axis);
  canonical::append(out, motion_.parameter);
  canonical::append(out, angle_);
  profile_->append_canonical(out);
}

// ---- tubular helicoid ----
TubularHelicoid::TubularHelicoid(const Vec3& center, double radius, ScrewMotion m, double angle)
    : a_(m.axis), c_(m.parameter), tube_(radius), angle_(angle) {
  foot_ = m.origin + (center - m.origin).dot(a_) * a_;
  const Vec3 radial = center - foot_;
  r_ = radial.norm();
  if (!(r_ > 1e-12 * (1 + center.norm())))
    throw Undefined("the sphere's centre lies on the axis, so its sweep is a cylinder, not a "
                    "tubular helicoid");
  x_ = radial / r_;
  y_ = a_.cross(x_);
}

ParameterBounds TubularHelicoid::bounds() const { return {0, kTwoPi, 0, angle_}; }

SurfaceJet TubularHelicoid::jet(double phi, double s) const {
  const double w = std::hypot(r_, c_);
  const double co = std::cos(s), si = std::sin(s);
  // Centre helix h and its Frenet normal N and binormal B, with sigma-derivatives.
  const Vec3 radial = co * x_ + si * y_, along = -si * x_ + co * y_;
  const Vec3 h[4] = {foot_ + r_ * radial + c_ * s * a_, r_ * along + c_ * a_, -r_ * radial,
                     -r_ * along};
  const Vec3 n[4] = {-radial, -along, radial, along};
  const Vec3 b0 = (r_ * a_ - c_ * along) / w;
  const Vec3 b[4] = {b0, (c_ / w) * radial, (c_ / w) * along, -(c_ / w) * radial};
  const double cp = std::cos(phi), sp = std::sin(phi);
  // d^k/dphi^k of (cos phi, sin phi).
  const double cph[4] = {cp, -sp, -cp, sp}, sph[4] = {sp, cp, -sp, -cp};
  auto S = [&](int kphi, int ks) {
    Vec3 v = tube_ * (cph[kphi] * n[ks] + sph[kphi] * b[ks]);
    if (kphi == 0) v += h[ks];
    return v;
  };
  SurfaceJet j;
  j.p = S(0, 0);
  j.du = S(1, 0);
  j.dv = S(0, 1);
  j.duu = S(2, 0);
  j.duv = S(1, 1);
  j.dvv = S(0, 2);
  j.duuu = S(3, 0);
  j.duuv = S(2, 1);
  j.duvv = S(1, 2);
  j.dvvv = S(0, 3);
  return j;
}

int TubularHelicoid::approximation_columns() const {
  return 8 + static_cast<int>(std::ceil(std::abs(angle_) / kTwoPi * 24));
}

void TubularHelicoid::append_canonical(std::string& out) const {
  out += "tubular_helicoid ";
  for (const Vec3* v : {&foot_, &a_, &x_}) canonical::append(out, *v);
  for (double d : {r_, c_, tube_, angle_}) canonical::append(out, d);
}

// ---- translation surface ----
TranslationSurface::TranslationSurface(CurvePtr profile, CurvePtr path)
    : profile_(std::move(profile)), path_(std::move(path)),
      start_(path_->point(path_->first_parameter())) {}

ParameterBounds TranslationSurface::bounds() const {
  return {profile_->first_parameter(), profile_->last_parameter(), path_->first_parameter(),
          path_->last_parameter()};
}

SurfaceJet TranslationSurface::jet(double u, double v) const {
  const CurveJet p = profile_->jet(u), l = path_->jet(v);
  const Vec3 z = Vec3::Zero();
  return {p.p + l.p - start_, p.d1, l.d1, p.d2, z, l.d2, p.d3, z, z, l.d3};
}

void TranslationSurface::append_canonical(std::string& out) const {
  out += "translation ";
  profile_->append_canonical(out);
  path_->append_canonical(out);
}

// ---- patched surface ----
PatchedSurface::PatchedSurface(std::vector<SurfacePtr> patches) : patches_(std::move(patches)) {}

ParameterBounds PatchedSurface::bounds() const {
  return {0, static_cast<double>(patches_.size()), 0, 1};
}

std::size_t PatchedSurface::patch_of(double u) const {
  const double k = std::floor(std::clamp(u, 0.0, static_cast<double>(patches_.size())));
  return std::min(patches_.size() - 1, static_cast<std::size_t>(std::max(0.0, k)));
}

SurfaceJet PatchedSurface::jet(double u, double v) const {
  const std::size_t k = patch_of(u);
  const ParameterBounds b = patches_[k]->bounds();
  const double su = b.u1 - b.u0, sv = b.v1 - b.v0;
  SurfaceJet j = patches_[k]->jet(b.u0 + (u - k) * su, b.v0 + v * sv);
  j.du *= su;
  j.dv *= sv;
  j.duu *= su * su;
  j.duv *= su * sv;
  j.dvv *= sv * sv;
  j.duuu *= su * su * su;
  j.duuv *= su * su * sv;
  j.duvv *= su * sv * sv;
  j.dvvv *= sv * sv * sv;
  return j;
}

Vec2 PatchedSurface::nearest_uv(const Vec3& q) const {
  Vec2 best(0, 0);
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < patches_.size(); ++k) {
    const Vec2 uv = patches_[k]->nearest_uv(q);
    const double d = (patches_[k]->point(uv.x(), uv.y()) - q).norm();
    if (d < best_d) {
      const ParameterBounds b = patches_[k]->bounds();
      best_d = d;
      best = Vec2(k + (uv.x() - b.u0) / (b.u1 - b.u0), (uv.y() - b.v0) / (b.v1 - b.v0));
    }
  }
  return best;
}

double PatchedSurface::area() const {
  double a = 0;
  for (const auto& p : patches_) a += p->area();
  return a;
}

BBox PatchedSurface::bbox() const {
  BBox b;
  for (const auto& p : patches_) b.add(p->bbox());
  return b;
}

opencascade::handle<Geom_Surface> PatchedSurface::to_occt() const {
  return patches_.front()->to_occt();
}

TopoDS_Shape PatchedSurface::to_face() const {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const auto& p : patches_) builder.Add(compound, p->to_face());
  return compound;
}

void PatchedSurface::append_canonical(std::string& out) const {
  out += "patches ";
  for (const auto& p : patches_) p->append_canonical(out);
}

}  // namespace c3d
