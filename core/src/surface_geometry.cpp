#include "c3d/core/surface_geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BndLib_AddSurface.hxx>
#include <Bnd_Box.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_Surface.hxx>
#include <TopoDS_Face.hxx>

#include "c3d/core/errors.h"
#include "canonical.h"
#include "geometry/gauss_legendre.h"
#include "geometry/occt_convert.h"
#include "geometry/occt_guard.h"

namespace c3d {

namespace {

/// The Gauss-Legendre rule's node k of 2 * kGaussLegendreHalf (negative ones first) and its weight.
double gauss_node(int k) {
  constexpr int h = detail::kGaussLegendreHalf;
  return k < h ? -detail::kGaussLegendreNodes[k] : detail::kGaussLegendreNodes[k - h];
}
double gauss_weight(int k) { return detail::kGaussLegendreWeights[k % detail::kGaussLegendreHalf]; }

double wrap(double x, double a, double b) {
  const double p = b - a;
  x = a + std::fmod(x - a, p);
  return x < a ? x + p : x;
}

double patch_area(const SurfaceGeometry& s, double u0, double u1, double v0, double v1) {
  const double mu = 0.5 * (u0 + u1), hu = 0.5 * (u1 - u0);
  const double mv = 0.5 * (v0 + v1), hv = 0.5 * (v1 - v0);
  double sum = 0;
  constexpr int n = 2 * detail::kGaussLegendreHalf;
  for (int i = 0; i < n; ++i) {
    const double xi = gauss_node(i), wi = gauss_weight(i);
    for (int j = 0; j < n; ++j) {
      const double xj = gauss_node(j), wj = gauss_weight(j);
      const SurfaceJet jt = s.jet(mu + hu * xi, mv + hv * xj);
      sum += wi * wj * jt.du.cross(jt.dv).norm();
    }
  }
  return sum * hu * hv;
}

double grid_area(const SurfaceGeometry& s, const ParameterBounds& b, int n) {
  double total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      total += patch_area(s, b.u0 + (b.u1 - b.u0) * i / n, b.u0 + (b.u1 - b.u0) * (i + 1) / n,
                          b.v0 + (b.v1 - b.v0) * j / n, b.v0 + (b.v1 - b.v0) * (j + 1) / n);
  return total;
}
}  // namespace

Vec2 SurfaceGeometry::normalize_uv(Vec2 uv) const {
  const ParameterBounds b = bounds();
  if (is_unbounded()) return uv;
  uv.x() = is_u_periodic() ? wrap(uv.x(), b.u0, b.u1) : std::clamp(uv.x(), b.u0, b.u1);
  uv.y() = is_v_periodic() ? wrap(uv.y(), b.v0, b.v1) : std::clamp(uv.y(), b.v0, b.v1);
  return uv;
}

Vec2 SurfaceGeometry::nearest_uv(const Vec3& q) const {
  const ParameterBounds b = bounds();
  const int n = std::max(4, search_samples());
  Vec2 best(b.u0, b.v0);
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Vec2 uv(b.u0 + (b.u1 - b.u0) * i / n, b.v0 + (b.v1 - b.v0) * j / n);
      const double d = (point(uv.x(), uv.y()) - q).squaredNorm();
      if (d < best_d) best_d = d, best = uv;
    }
  // Newton on the gradient of |x(u,v) - q|^2 / 2, damped so it never gets worse.
  const Vec2 limit((b.u1 - b.u0) / n, (b.v1 - b.v0) / n);
  Vec2 uv = best;
  for (int it = 0; it < 50; ++it) {
    const SurfaceJet j = jet(uv.x(), uv.y());
    const Vec3 r = j.p - q;
    const Vec2 g(r.dot(j.du), r.dot(j.dv));
    Eigen::Matrix2d h;
    h << j.du.dot(j.du) + r.dot(j.duu), j.du.dot(j.dv) + r.dot(j.duv),
        j.du.dot(j.dv) + r.dot(j.duv), j.dv.dot(j.dv) + r.dot(j.dvv);
    Vec2 step = -h.ldlt().solve(g);
    if (!step.allFinite() || h.determinant() <= 0)  // fall back to a gradient step
      step = -g / std::max(1e-300, j.du.squaredNorm() + j.dv.squaredNorm());
    step = step.cwiseMax(-limit).cwiseMin(limit);
    Vec2 next = normalize_uv(uv + step);
    const double now = r.squaredNorm();
    for (int k = 0; k < 30 && (point(next.x(), next.y()) - q).squaredNorm() > now; ++k) {
      step *= 0.5;
      next = normalize_uv(uv + step);
    }
    if ((point(next.x(), next.y()) - q).squaredNorm() > now) break;
    const bool done = (next - uv).norm() <= 1e-15 * std::max(1.0, uv.norm());
    uv = next;
    if (done) break;
  }
  return uv;
}

double SurfaceGeometry::area() const {
  // Tensor Gauss-Legendre on exact derivatives, refined until two grids agree.
  const ParameterBounds b = bounds();
  double previous = grid_area(*this, b, 4);
  for (int n = 8; n <= 64; n *= 2) {
    const double a = grid_area(*this, b, n);
    if (std::abs(a - previous) <= 1e-13 * std::abs(a)) return a;
    previous = a;
  }
  return previous;
}

BBox SurfaceGeometry::bbox() const {
  return detail::occt_guarded("the surface's box", [&] {
    const ParameterBounds pb = bounds();
    Bnd_Box box;
    BndLib_AddSurface::AddOptimal(GeomAdaptor_Surface(to_occt()), pb.u0, pb.u1, pb.v0, pb.v1, 0.0,
                                  box);
    return to_bbox(box);
  });
}

double SurfaceGeometry::cached_area() const {
  std::call_once(area_once_, [this] {
    try {
      area_ = area();
    } catch (const Undefined& e) {
      area_undefined_ = true;
      area_reason_ = e.what();
    }
  });
  if (area_undefined_) throw Undefined(area_reason_);
  return area_;
}

const BBox& SurfaceGeometry::cached_bbox() const {
  std::call_once(bbox_once_, [this] { bbox_ = bbox(); });
  return bbox_;
}

TopoDS_Shape SurfaceGeometry::to_face() const {
  return detail::occt_guarded("the surface's face", [&] {
    const ParameterBounds b = bounds();
    BRepBuilderAPI_MakeFace mk(to_occt(), b.u0, b.u1, b.v0, b.v1, 1e-7);
    if (!mk.IsDone()) throw Undefined("OpenCASCADE could not build a face of this surface");
    return TopoDS_Shape(mk.Face());
  });
}

void SurfaceGeometry::append_canonical(std::string& out) const {
  out += "surface ";
  const ParameterBounds b = bounds();
  for (double x : {b.u0, b.u1, b.v0, b.v1}) canonical::append(out, x);
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      const SurfaceJet jt =
          jet(b.u0 + (b.u1 - b.u0) * i / 4, b.v0 + (b.v1 - b.v0) * j / 4);
      canonical::append(out, jt.p);
      canonical::append(out, jt.du);
      canonical::append(out, jt.dv);
    }
}

}  // namespace c3d
