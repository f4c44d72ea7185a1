// One Euro filter: passes a constant, smooths jitter at rest, follows fast
// motion with little lag, and takes its time from the samples.
#include <gtest/gtest.h>

#include <cmath>

#include "c3d/ar_runtime/one_euro_filter.h"
#include "c3d/core/seeded_random.h"

namespace c3d::ar {
namespace {

TEST(ArOneEuro, AlphaIsTheFirstOrderLowPassFactor) {
  // alpha = 1 / (1 + tau / dt), tau = 1 / (2 pi fc)
  EXPECT_DOUBLE_EQ(one_euro_alpha(1.0, 1.0 / 30), 1.0 / (1.0 + (1.0 / (2 * M_PI)) * 30));
}

TEST(ArOneEuro, FirstValuePassesAndConstantStaysConstant) {
  OneEuroFilter f({1.0, 0.5, 1.0});
  EXPECT_EQ(f.filter(3.25, 0.0), 3.25);
  for (int i = 1; i < 50; ++i) EXPECT_DOUBLE_EQ(f.filter(3.25, i / 30.0), 3.25);
}

TEST(ArOneEuro, ReducesJitterAtRest) {
  c3d::SeededRandom rng(7);
  OneEuroFilter f({1.0, 0.0, 1.0});
  double raw = 0, filtered = 0;
  for (int i = 0; i < 300; ++i) {
    const double x = 0.001 * rng.normal();
    const double y = f.filter(x, i / 30.0);
    if (i >= 30) {
      raw += x * x;
      filtered += y * y;
    }
  }
  EXPECT_LT(std::sqrt(filtered), 0.5 * std::sqrt(raw));
}

TEST(ArOneEuro, BetaCutsTheLagOfFastMotion) {
  // A ramp of 0.5 m/s: the lag of a first-order filter settles at v * tau.
  OneEuroFilter slow({1.0, 0.0, 1.0}), fast({1.0, 50.0, 1.0});
  double lag_slow = 0, lag_fast = 0;
  for (int i = 0; i <= 90; ++i) {
    const double t = i / 30.0, x = 0.5 * t;
    lag_slow = x - slow.filter(x, t);
    lag_fast = x - fast.filter(x, t);
  }
  EXPECT_GT(lag_slow, 0.05);  // about 0.5 * (1/(2 pi) - ...) : centimetres behind
  EXPECT_LT(lag_fast, 0.2 * lag_slow);
}

TEST(ArOneEuro, RepeatedTimeReturnsThePreviousOutput) {
  OneEuroFilter f;
  f.filter(1.0, 0.0);
  const double y = f.filter(2.0, 0.1);
  EXPECT_EQ(f.filter(5.0, 0.1), y);
  EXPECT_EQ(f.filter(5.0, 0.05), y);
}

TEST(ArOneEuro, PoseFilterSmoothsRotationAndKeepsItUnit) {
  PoseFilter f({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0});
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  f.filter(a, 0.0);
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(0.01, 0, 0);
  const Eigen::Isometry3d out = f.filter(b, 1.0 / 30);
  const double angle = Eigen::AngleAxisd(out.linear()).angle();
  EXPECT_GT(angle, 0.0);
  EXPECT_LT(angle, 0.2);
  EXPECT_NEAR((out.linear() * out.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_GT(out.translation().x(), 0.0);
  EXPECT_LT(out.translation().x(), 0.01);
  // Converges to the still target.
  Eigen::Isometry3d last = out;
  for (int i = 2; i < 200; ++i) last = f.filter(b, i / 30.0);
  EXPECT_NEAR(Eigen::AngleAxisd(last.linear()).angle(), 0.2, 1e-6);
  EXPECT_NEAR(last.translation().x(), 0.01, 1e-8);
}

}  // namespace
}  // namespace c3d::ar
