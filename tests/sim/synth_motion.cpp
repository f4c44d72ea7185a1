// The synthesizer's motion: the minimum-jerk profile against its closed form
// and the orientations of head, pen and panel.
#include <gtest/gtest.h>

#include <cmath>

#include "c3d/sim/synth/motion.h"

namespace {

using namespace c3d;
using namespace c3d::sim::synth;

TEST(SynthMotion, MinimumJerkMatchesItsClosedForm) {
  const Vec3 a(0.1, -0.2, 0.3), b(0.5, 0.4, -0.1);
  EXPECT_EQ(minimum_jerk(a, b, 0.0), a);
  EXPECT_EQ(minimum_jerk(a, b, 1.0), b);  // exactly on the target
  EXPECT_LT((minimum_jerk(a, b, 0.5) - (a + b) / 2).norm(), 1e-15);
  for (double tau : {0.1, 0.25, 0.7, 0.9}) {
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    EXPECT_LT((minimum_jerk(a, b, tau) - (a + s * (b - a))).norm(), 4e-15) << tau;
  }
  // At rest at both ends: velocity and acceleration vanish (s' = 30 tau^2 (1 - tau)^2).
  const double h = 1e-4;
  EXPECT_LT((minimum_jerk(a, b, h) - a).norm() / h, 1e-5);
  EXPECT_LT((b - minimum_jerk(a, b, 1 - h)).norm() / h, 1e-5);
  // Peak speed at the middle: 1.875 times the mean speed.
  const double mid = (minimum_jerk(a, b, 0.5 + h) - minimum_jerk(a, b, 0.5 - h)).norm() / (2 * h);
  EXPECT_NEAR(mid / (b - a).norm(), 1.875, 1e-6);
}

TEST(SynthMotion, ReachDurationsGrowWithTheSquareRootOfTheDistance) {
  EXPECT_DOUBLE_EQ(reach_duration(0), 0.25);
  EXPECT_DOUBLE_EQ(reach_duration(0.25), 0.25 + 0.55 * 0.5);
  EXPECT_GT(reach_duration(1.0), reach_duration(0.5));
}

TEST(SynthMotion, HeadPenAndPanelFaceWhereTheyShould) {
  const Vec3 eye(0, -0.8, 0.5), target(0.2, 0.1, 0.2);
  const auto hmd = look_at(eye, target);
  EXPECT_LT(((hmd * -Vec3::UnitZ()) - (target - eye).normalized()).norm(), 1e-12);
  EXPECT_GT((hmd * Vec3::UnitY()).z(), 0);  // up is up
  EXPECT_NEAR(hmd.norm(), 1, 1e-15);
  const Vec3 hand(0.2, -0.6, 0.1), tip(0.0, 0.0, 0.3);
  EXPECT_LT(((pen_orientation(hand, tip) * Vec3::UnitX()) - (tip - hand).normalized()).norm(), 1e-12);
  const Vec3 pip(-0.3, -0.4, 0.1);
  const auto panel = panel_facing(pip, eye);
  EXPECT_LT(((panel * Vec3::UnitZ()) - (eye - pip).normalized()).norm(), 1e-12);
  // The panel's x is the world's x, tilted into the panel's plane.
  const Vec3 z = (eye - pip).normalized();
  const Vec3 x = (Vec3::UnitX() - Vec3::UnitX().dot(z) * z).normalized();
  EXPECT_LT(((panel * Vec3::UnitX()) - x).norm(), 1e-12);
}

}  // namespace
