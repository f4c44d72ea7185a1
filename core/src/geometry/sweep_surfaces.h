#pragma once
// Exact sweep surfaces: their derivatives follow from the profile's and the
// motion's, so curvatures on them are exact.
#include <mutex>
#include <vector>

#include <Geom_Surface.hxx>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/surface_geometry.h"

namespace c3d {

/// Base for surfaces whose OpenCASCADE form is an interpolating B-spline of
/// exact points (display, bbox, booleans only).
class ApproximatedSurface : public SurfaceGeometry {
 public:
  /// Its parameters run over [0, 1]^2, not over bounds().
  opencascade::handle<Geom_Surface> to_occt() const override;
  /// From exact points (the interpolant would be read outside its domain).
  BBox bbox() const override;
  TopoDS_Shape to_face() const override;

 protected:
  virtual int approximation_rows() const { return 24; }
  virtual int approximation_columns() const { return 24; }

 private:
  mutable std::once_flag once_;
  mutable opencascade::handle<Geom_Surface> occt_;
};

/// A screw motion about an axis: rotation by sigma (counter-clockwise seen
/// against the axis direction) and translation c*sigma along it.
struct ScrewMotion {
  Vec3 origin, axis;  // axis: unit
  double parameter;   // c; 0 gives a rotation (surfaces of revolution)
  /// L_sigma^(k) applied to a vector (k-th sigma-derivative of the rotation).
  Vec3 rotate(const Vec3& v, double sigma, int derivative = 0) const;
  Vec3 apply(const Vec3& p, double sigma) const;
};

/// S(u, sigma) = screw(sigma)(profile(u)), u the profile's parameter, sigma in
/// [0, angle]. Every family of helical sweeps of lines, circles and curves
/// (right/skew, closed/open ruled helicoids, developable, circle helicoids)
/// and, with parameter 0, surfaces of revolution.
class HelicalSweepSurface final : public ApproximatedSurface {
 public:
  HelicalSweepSurface(CurvePtr profile, ScrewMotion motion, double angle);
  ParameterBounds bounds() const override;
  bool is_v_periodic() const override;
  SurfaceJet jet(double u, double v) const override;
  void append_canonical(std::string& out) const override;

 private:
  int approximation_columns() const override;
  CurvePtr profile_;
  ScrewMotion motion_;
  double angle_;
};

/// The envelope of a sphere of radius R under a helical motion: the pipe of
/// radius R about the helix of its centre, with that helix's Frenet frame.
/// u = phi around the tube in [0, 2 pi), v = sigma in [0, angle].
class TubularHelicoid final : public ApproximatedSurface {
 public:
  /// Throws Undefined if the centre lies on the axis.
  TubularHelicoid(const Vec3& center, double radius, ScrewMotion motion, double angle);
  ParameterBounds bounds() const override;
  bool is_u_periodic() const override { return true; }
  SurfaceJet jet(double u, double v) const override;
  void append_canonical(std::string& out) const override;

 private:
  int approximation_columns() const override;
  Vec3 foot_, a_, x_, y_;
  double r_, c_, tube_, angle_;
};

/// Translation surface p(u) + (l(v) - l(v0)).
class TranslationSurface final : public ApproximatedSurface {
 public:
  TranslationSurface(CurvePtr profile, CurvePtr path);
  ParameterBounds bounds() const override;
  SurfaceJet jet(double u, double v) const override;
  void append_canonical(std::string& out) const override;

 private:
  CurvePtr profile_, path_;
  Vec3 start_;
};

/// Several surfaces as one: patch k covers u in [k, k+1], v in [0, 1], each
/// mapped linearly onto that patch's own bounds.
class PatchedSurface final : public SurfaceGeometry {
 public:
  explicit PatchedSurface(std::vector<SurfacePtr> patches);
  ParameterBounds bounds() const override;
  SurfaceJet jet(double u, double v) const override;
  Vec2 nearest_uv(const Vec3& q) const override;
  double area() const override;
  BBox bbox() const override;
  opencascade::handle<Geom_Surface> to_occt() const override;
  TopoDS_Shape to_face() const override;
  void append_canonical(std::string& out) const override;
  const std::vector<SurfacePtr>& patches() const { return patches_; }

 private:
  std::size_t patch_of(double u) const;
  std::vector<SurfacePtr> patches_;
};

}  // namespace c3d
