#pragma once
// A branch of the intersection of two surfaces, evaluated exactly: points are
// refined onto both surfaces by Newton's method and derivatives come from the
// surfaces' derivatives by implicit differentiation. OpenCASCADE's
// approximating curve serves only as a seed (parameter, orientation, display).
#include <mutex>
#include <vector>

#include <Geom_Curve.hxx>

#include "c3d/core/curve_geometry.h"
#include "c3d/core/intersection_jet.h"

namespace c3d {

class IntersectionCurve final : public CurveGeometry {
 public:
  IntersectionCurve(SurfacePtr s1, SurfacePtr s2, opencascade::handle<Geom_Curve> seed,
                    double first, double last);
  double first_parameter() const override { return first_; }
  double last_parameter() const override { return last_; }
  bool is_periodic() const override { return periodic_; }
  /// Point and derivatives with respect to t of the point of S1 n S2 in the
  /// seed's normal plane at t.
  CurveJet jet(double t) const override;
  Vec3 point(double t) const override;
  double nearest_parameter(const Vec3& q) const override;
  /// Refines q onto S1 n S2 directly (the branch through the nearest point).
  Vec3 nearest_point(const Vec3& q) const override;
  CurveJet jet_near(const Vec3& p, double& distance) const override;
  opencascade::handle<Geom_Curve> to_occt() const override { return seed_; }
  BBox bbox() const override;

  const SurfacePtr& first_surface() const { return s1_; }
  const SurfacePtr& second_surface() const { return s2_; }

 private:
  SeedJet seed_jet(double t) const;
  IntersectionParameters refine_at(const SeedJet& s) const;
  IntersectionParameters guess_near(const Vec3& q) const;
  /// Seed parameter nearest to q (on the seed only: cheap).
  double seed_parameter_near(const Vec3& q) const;
  struct Sample {
    double t;
    Vec3 p;
    IntersectionParameters at;
  };
  /// Samples of the exact curve along the seed, followed by continuation,
  /// giving Newton good starting parameters anywhere on the branch.
  const std::vector<Sample>& samples() const;
  SurfacePtr s1_, s2_;
  mutable std::once_flag samples_once_;
  mutable std::vector<Sample> samples_;
  opencascade::handle<Geom_Curve> seed_;
  double first_, last_;
  bool periodic_;
};

/// The part itself when both its ends can be refined onto the two surfaces;
/// otherwise the part with each failing end moved inwards to where refining
/// starts to succeed (bisection to 2^-40 of the range): the ends of a section
/// that runs into a singular point (a node, where the surfaces touch) or an
/// unrefinable seam. nullptr when no sample of the part can be refined.
std::shared_ptr<const IntersectionCurve> refinable_stretch(std::shared_ptr<const IntersectionCurve> part);

}  // namespace c3d
