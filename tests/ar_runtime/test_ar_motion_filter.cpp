// The motion-model filter (motion_model_filter.h) and the pose uncertainty it
// takes its measurement noise from (pose_information.h): no lag on motion at
// constant velocity, less jitter at rest, the rotation on the manifold, and
// the pose covariance sigma^2 (J^T W J)^-1 against Monte Carlo fits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include <Eigen/Cholesky>

#include "ar_test_support.h"
#include "c3d/ar_runtime/motion_model_filter.h"
#include "c3d/ar_runtime/pose_information.h"
#include "c3d/ar_runtime/rig_pose.h"
#include "c3d/core/seeded_random.h"

namespace c3d::ar {
namespace {

Matrix6d diagonal_covariance(double position_sigma, double rotation_sigma) {
  Matrix6d C = Matrix6d::Zero();
  C.diagonal() << Eigen::Vector3d::Constant(position_sigma * position_sigma),
      Eigen::Vector3d::Constant(rotation_sigma * rotation_sigma);
  return C;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  T.linear() = R;
  return T;
}

TEST(ArMotionFilter, FirstPosePassesAndAStillPoseStaysExactly) {
  MotionModelFilter f;
  const Eigen::Isometry3d pose = at({0.1, -0.2, 0.5}, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix());
  const Matrix6d C = diagonal_covariance(2e-4, 1e-3);
  EXPECT_TRUE(f.filter(pose, C, 0.0).isApprox(pose, 1e-15));
  for (int i = 1; i < 60; ++i) {
    const Eigen::Isometry3d out = f.filter(pose, C, i / 30.0);
    EXPECT_LT((out.translation() - pose.translation()).norm(), 1e-12);
    EXPECT_LT(Eigen::AngleAxisd(out.linear() * pose.linear().transpose()).angle(), 1e-12);
  }
  EXPECT_LT(f.moving_probability(), 0.05);
}

TEST(ArMotionFilter, ConstantVelocityIsFollowedWithoutLag) {
  // A ramp of 0.2 m/s and a turn of 1 rad/s (past 180 degrees in all: the
  // rotation vector is kept relative to a reference that follows the estimate).
  MotionModelFilter f;
  const Matrix6d C = diagonal_covariance(2e-4, 1e-3);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -1, 0.2).normalized();
  double position_error = 0, angle_error = 0;
  for (int i = 0; i < 120; ++i) {
    const double t = i / 30.0;
    const Eigen::Isometry3d truth = at(Eigen::Vector3d(0.2 * t, -0.1 * t, 0.5), Eigen::AngleAxisd(1.0 * t, axis).toRotationMatrix());
    const Eigen::Isometry3d out = f.filter(truth, C, t);
    if (t > 1.0) {
      position_error = std::max(position_error, (out.translation() - truth.translation()).norm());
      angle_error = std::max(angle_error, Eigen::AngleAxisd(out.linear() * truth.linear().transpose()).angle());
    }
    EXPECT_NEAR((out.linear() * out.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  }
  EXPECT_LT(position_error, 1e-6);  // a One Euro filter trails such a ramp by millimetres
  EXPECT_LT(angle_error, 1e-5);
  EXPECT_GT(f.moving_probability(), 0.95);
  EXPECT_GT(f.turning_probability(), 0.95);
  // The prediction carries the motion on.
  const auto ahead = f.predict(119 / 30.0 + 0.05);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->translation().x(), 0.2 * (119 / 30.0 + 0.05), 1e-5);
}

/// RMS errors (metres) of the raw and filtered positions over noisy
/// measurements of a path, after the first second.
std::pair<double, double> noisy_errors(const std::function<Eigen::Vector3d(double)>& path, double sigma_xy, double sigma_z,
                                       const MotionModelParams& params = {}, unsigned seed = 11) {
  c3d::SeededRandom rng(seed);
  Matrix6d C = diagonal_covariance(sigma_xy, 1e-3);
  C(2, 2) = sigma_z * sigma_z;
  MotionModelFilter f(params);
  double raw = 0, filtered = 0;
  int count = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = i / 30.0;
    const Eigen::Vector3d truth = path(t);
    const double dx = sigma_xy * rng.normal(), dy = sigma_xy * rng.normal(), dz = sigma_z * rng.normal();
    const Eigen::Vector3d measured = truth + Eigen::Vector3d(dx, dy, dz);
    const Eigen::Isometry3d out = f.filter(at(measured), C, t);
    if (t < 1.0) continue;
    raw += (measured - truth).squaredNorm();
    filtered += (out.translation() - truth).squaredNorm();
    ++count;
  }
  return {std::sqrt(raw / count), std::sqrt(filtered / count)};
}

TEST(ArMotionFilter, HalvesTheJitterAtRest) {
  const auto [raw, filtered] = noisy_errors([](double) { return Eigen::Vector3d(0, 0, 0.5); }, 1e-4, 5e-4);
  EXPECT_LT(filtered, 0.5 * raw) << raw << " " << filtered;
}

TEST(ArMotionFilter, InMotionIsAsCloseToTheTruthAsTheMeasurements) {
  // A hand's Lissajous path, 5-30 cm/s: the filter must not lag behind it.
  const auto [raw, filtered] = noisy_errors(
      [](double t) {
        return Eigen::Vector3d(0.05 * std::sin(2 * M_PI * 0.7 * t), 0.03 * std::sin(2 * M_PI * 0.5 * t + 1), 0.5);
      },
      1e-4, 5e-4);
  EXPECT_LT(filtered, 1.05 * raw) << raw << " " << filtered;
}

TEST(ArMotionFilter, ASlowSwayOfAboutOneSigmaAFrameIsFollowedWithoutLag) {
  // A head 0.8 m from the board: its position sigma about 1 mm, its sway
  // 2 cm at 0.4 Hz (up to 5 cm/s: 1.7 mm a frame). Such a motion fits
  // neither the rest model nor the manoeuvring one; the steady model follows
  // it, and the two-model filter (no steady model) trails it.
  const auto sway = [](double t) {
    return Eigen::Vector3d(0.02 * std::sin(2 * M_PI * 0.4 * t), 0.015 * std::sin(2 * M_PI * 0.3 * t), 0.8);
  };
  MotionModelParams two_models;
  two_models.steady_position_q = two_models.steady_rotation_q = 0;
  for (const unsigned seed : {11u, 12u, 13u}) {
    const auto [raw, filtered] = noisy_errors(sway, 1e-3, 1e-3, {}, seed);
    const auto [raw2, trailing] = noisy_errors(sway, 1e-3, 1e-3, two_models, seed);
    EXPECT_LT(filtered, raw) << "seed " << seed << ": " << raw << " " << filtered;
    EXPECT_GT(trailing, 1.2 * filtered) << "seed " << seed << ": " << trailing << " " << filtered;
  }
}

/// A hand's stroke across the view: 0.25 m/s back and forth over 18 cm,
/// reversing within 0.1 s (its corners rounded), at a constant depth.
Eigen::Vector3d stroke(double t) {
  const double speed = 0.25, half = 0.09, period = 4 * half / speed;
  auto triangle = [&](double u) {
    const double x = std::fmod(u + 10 * period, period);
    return x < period / 2 ? -half + speed * x : 3 * half - speed * x;
  };
  double sum = 0;
  for (int i = 0; i < 20; ++i) sum += triangle(t - 0.1 * (i + 0.5) / 20);
  return Eigen::Vector3d(sum / 20, 0.01, 0.55);
}

TEST(ArMotionFilter, PerAxisModelsAverageTheDepthOfAStrokeAcrossTheRay) {
  // A tag's depth is some 15 times less certain than its place across the
  // image (3 mm against 0.2 mm). With models per axis (position_per_axis)
  // the depth of a stroke across the ray, which the stroke does not change,
  // stays with the rest or steady model while the lateral axes manoeuvre;
  // with one set of models for the whole position every axis follows each
  // frame. With the ray turned by 20 degrees from the stroke's normal the
  // depth axis sees a third of the reversals and the gain is gone (printed:
  // why the option is off by default, docs/ar.md).
  auto run = [&](double turn_deg, bool per_axis, unsigned seed) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(turn_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d sigma(2e-4, 2e-4, 3e-3);
    Matrix6d C = diagonal_covariance(1, 1e-3);
    C.topLeftCorner<3, 3>() = turn * sigma.cwiseAbs2().asDiagonal() * turn.transpose();
    const Eigen::Matrix3d L = Eigen::LLT<Eigen::Matrix3d>(C.topLeftCorner<3, 3>()).matrixL();
    MotionModelParams params;
    params.position_per_axis = per_axis;
    MotionModelFilter f(params);
    c3d::SeededRandom rng(seed);
    double depth_raw = 0, depth = 0, lateral_raw = 0, lateral = 0;
    int count = 0;
    for (int i = 0; i < 240; ++i) {
      const double t = i / 30.0;
      const Eigen::Vector3d truth = stroke(t);
      const Eigen::Vector3d measured = truth + L * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
      const Eigen::Vector3d e = turn.transpose() * (f.filter(at(measured), C, t).translation() - truth);
      const Eigen::Vector3d r = turn.transpose() * (measured - truth);
      if (t < 1.0) continue;
      depth_raw += r.z() * r.z();
      depth += e.z() * e.z();
      lateral_raw += r.head<2>().squaredNorm();
      lateral += e.head<2>().squaredNorm();
      ++count;
    }
    return Eigen::Vector4d(std::sqrt(depth_raw / count), std::sqrt(depth / count), std::sqrt(lateral_raw / count),
                           std::sqrt(lateral / count));
  };
  for (const unsigned seed : {21u, 22u, 23u}) {
    for (const double turn : {0.0, 20.0}) {
      const Eigen::Vector4d axes = run(turn, true, seed), joint = run(turn, false, seed);
      std::printf("stroke seed %u, ray turned %.0f deg: depth raw %.3f, per axis %.3f, joint %.3f mm; lateral raw %.3f, "
                  "per axis %.3f, joint %.3f mm\n",
                  seed, turn, 1e3 * axes(0), 1e3 * axes(1), 1e3 * joint(1), 1e3 * axes(2), 1e3 * axes(3), 1e3 * joint(3));
      if (turn != 0.0) continue;
      EXPECT_LT(axes(1), 0.6 * joint(1)) << "seed " << seed;
      EXPECT_LT(axes(1), 0.6 * axes(0)) << "seed " << seed;
      EXPECT_LT(axes(3), 1.1 * axes(2)) << "seed " << seed;
    }
  }
}

TEST(ArMotionFilter, RepeatedTimeReturnsThePreviousEstimate) {
  MotionModelFilter f;
  const Matrix6d C = diagonal_covariance(2e-4, 1e-3);
  f.filter(at({0, 0, 0.5}), C, 0.0);
  const Eigen::Isometry3d y = f.filter(at({0.01, 0, 0.5}), C, 0.1);
  EXPECT_TRUE(f.filter(at({0.05, 0, 0.5}), C, 0.1).isApprox(y, 1e-15));
  EXPECT_TRUE(f.filter(at({0.05, 0, 0.5}), C, 0.05).isApprox(y, 1e-15));
  f.reset();
  EXPECT_FALSE(f.primed());
  EXPECT_FALSE(f.predict(1.0).has_value());
}

TEST(ArMotionFilter, TrustsTheMeasurementAlongItsWellDeterminedAxes) {
  // Depth noise 25 times the lateral: at rest the filter averages depth over
  // many frames, but a lateral step of 2 mm (10 lateral sigmas) is taken at once.
  MotionModelFilter f;
  Matrix6d C = diagonal_covariance(2e-5, 1e-3);
  C(2, 2) = 5e-4 * 5e-4;
  for (int i = 0; i < 30; ++i) f.filter(at({0, 0, 0.5}), C, i / 30.0);
  Eigen::Isometry3d out;
  for (int i = 30; i < 33; ++i) out = f.filter(at({0.002, 0, 0.5}), C, i / 30.0);
  EXPECT_NEAR(out.translation().x(), 0.002, 1e-4);
}

/// One 5 cm tag at 0.4 m, seen at an angle, and its corners' information.
struct OneTag {
  std::vector<RigTag> tags{RigTag{7, 0.05, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()}};
  CameraModel camera = test::test_camera();
  Eigen::Isometry3d camera_from_tag =
      test::pose({0.03, -0.02, 0.4}, 180 + 35, Vec3(1, 0.3, 0)) ;
  std::array<cv::Point2d, 4> projected() const {
    std::array<cv::Point2d, 4> q;
    const auto corners = tags[0].corners();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d P = camera_from_tag * corners[k];
      q[k] = {camera.fx * P.x() / P.z() + camera.cx, camera.fy * P.y() / P.z() + camera.cy};
    }
    return q;
  }
};

TEST(ArPoseInformation, InverseCovarianceMatchesMonteCarloFits) {
  // Corners drawn with covariance sigma^2 W^-1 (the detector's noise model):
  // the fitted poses scatter as sigma^2 (J^T W J)^-1, and chi2 / dof
  // estimates sigma^2.
  const OneTag scene;
  const auto truth = scene.projected();
  const auto W = corner_information(truth);
  const double sigma2 = 0.5;  // pixels^3: a 0.1 px corner on 50 px edges
  c3d::SeededRandom rng(5);
  Matrix6d sum = Matrix6d::Zero();
  double chi2 = 0;
  int dof = 0;
  const int trials = 400;
  PoseInformation predicted;
  for (int k = 0; k < trials; ++k) {
    TagDetection d;
    d.id = 7;
    for (int c = 0; c < 4; ++c) {
      Eigen::Matrix2d Wc;
      Wc << W[c](0, 0), W[c](0, 1), W[c](1, 0), W[c](1, 1);
      const Eigen::Matrix2d L = Eigen::LLT<Eigen::Matrix2d>(sigma2 * Wc.inverse()).matrixL();
      const Eigen::Vector2d e = L * Eigen::Vector2d(rng.normal(), rng.normal());
      d.corners[c] = truth[c] + cv::Point2d(e.x(), e.y());
    }
    d.center = 0.25 * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
    RigPoseOptions o;
    o.border_margin_px = 0;
    const auto pose = estimate_rig_pose(scene.tags, {d}, scene.camera, o, scene.camera_from_tag);
    ASSERT_TRUE(pose.has_value());
    const Eigen::Isometry3d& T = pose->camera_from_rig;
    Eigen::Matrix<double, 6, 1> delta;
    delta << T.translation() - scene.camera_from_tag.translation(),
        Eigen::AngleAxisd(T.linear() * scene.camera_from_tag.linear().transpose()).angle() *
            Eigen::AngleAxisd(T.linear() * scene.camera_from_tag.linear().transpose()).axis();
    sum += delta * delta.transpose();
    chi2 += pose->information.chi2;
    dof += pose->information.dof;
    predicted = pose->information;
  }
  const Matrix6d measured = sum / trials;
  const Matrix6d expected = sigma2 * predicted.information.inverse();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(measured(i, i) / expected(i, i), 1.0, 0.2) << i;
  EXPECT_NEAR(chi2 / dof / sigma2, 1.0, 0.15);
}

TEST(ArPoseInformation, CovarianceOfTheInverseIsItsFirstOrderChange) {
  // covariance_of_inverse's Jacobian against finite differences of the inverse pose.
  const Eigen::Isometry3d T = test::pose({0.05, -0.1, 0.6}, 200, Vec3(1, 0.2, -0.3));
  for (int k = 0; k < 6; ++k) {
    Matrix6d C = Matrix6d::Zero();
    C(k, k) = 1;
    const Matrix6d G = covariance_of_inverse(C, T);  // = g g^T for the column g of the Jacobian
    const double h = 1e-6;
    Eigen::Isometry3d Tp = T;
    if (k < 3) Tp.translation()[k] += h;
    else Tp.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k - 3)).toRotationMatrix() * T.linear();
    const Eigen::Isometry3d a = T.inverse(), b = Tp.inverse();
    Eigen::Matrix<double, 6, 1> g;
    const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
    g << (b.translation() - a.translation()) / h, turn.angle() * turn.axis() / h;
    EXPECT_LT((G - g * g.transpose()).norm(), 1e-5) << k;
  }
}

TEST(ArPoseInformation, TheCameraPoseUncertaintyReachesTheDeviceWithItsLeverArm) {
  // The device's world pose W D under a perturbed camera pose (c + dc,
  // exp(dphi) R_wc): the added covariance is g g^T for the column g of the
  // first-order change of (position, rotation) of W D, checked against finite
  // differences; the device's own covariance is carried as before.
  const Eigen::Isometry3d W = test::pose({0.1, -0.6, 0.5}, 110, Vec3(1, -0.3, 0.2));
  const Eigen::Isometry3d D = test::pose({0.04, -0.02, 0.55}, 160, Vec3(0.2, 1, 0.1));
  Matrix6d own = Matrix6d::Zero();
  own.diagonal() << 1e-8, 2e-8, 9e-8, 1e-6, 2e-6, 3e-6;
  EXPECT_LT((world_covariance_of_object(own, W, Matrix6d::Zero(), D) - world_covariance_of_object(own, W)).norm(), 1e-18);
  for (int k = 0; k < 6; ++k) {
    Matrix6d C = Matrix6d::Zero();
    C(k, k) = 1;
    const Matrix6d G = world_covariance_of_object(Matrix6d::Zero(), W, C, D);
    const double h = 1e-6;
    Eigen::Isometry3d Wp = W;
    if (k < 3) Wp.translation()[k] += h;
    else Wp.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k - 3)).toRotationMatrix() * W.linear();
    const Eigen::Isometry3d a = W * D, b = Wp * D;
    Eigen::Matrix<double, 6, 1> g;
    const Eigen::AngleAxisd turn(b.linear() * a.linear().transpose());
    g << (b.translation() - a.translation()) / h, turn.angle() * turn.axis() / h;
    EXPECT_LT((G - g * g.transpose()).norm(), 1e-5) << k;
  }
}

}  // namespace
}  // namespace c3d::ar
