#include "c3d/ar_runtime/motion_model_filter.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace c3d::ar {
namespace {

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

void RestOrMotionModels::start(const Eigen::Vector3d& z, const Eigen::Matrix3d& covariance, double speed) {
  for (int j = 0; j < kModels; ++j) {
    x[j].setZero();
    x[j].head<3>() = z;
    P[j].setZero();
    P[j].topLeftCorner<3, 3>() = covariance;
    P[j].bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * speed * speed;
    mu[j] = j == 1 && !steady ? 0.0 : 1.0 / (steady ? 3 : 2);
  }
}

void RestOrMotionModels::predict(double dt, const double q[kModels], double p_switch) {
  // Mixing: each model starts from the mixture its predecessors give it.
  const int others = steady ? kModels - 1 : kModels - 2;
  double pi[kModels][kModels];
  for (int i = 0; i < kModels; ++i)
    for (int j = 0; j < kModels; ++j)
      pi[i][j] = !steady && (i == 1 || j == 1) ? 0.0 : i == j ? 1 - p_switch : p_switch / others;
  State x0[kModels];
  Covariance P0[kModels];
  for (int j = 0; j < kModels; ++j) {
    predicted_mu[j] = 0;
    for (int i = 0; i < kModels; ++i) predicted_mu[j] += pi[i][j] * mu[i];
    x0[j] = x[j];
    P0[j] = P[j];
    if (!(predicted_mu[j] > 0)) continue;  // the steady model, switched off
    x0[j].setZero();
    P0[j].setZero();
    for (int i = 0; i < kModels; ++i) x0[j] += pi[i][j] * mu[i] / predicted_mu[j] * x[i];
    for (int i = 0; i < kModels; ++i) {
      const State d = x[i] - x0[j];
      P0[j] += pi[i][j] * mu[i] / predicted_mu[j] * (P[i] + d * d.transpose());
    }
  }
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // At rest: the value stays (a random walk of spectral density q[0]), the
  // rate is zero. A rest model with a rate of its own would follow a steady
  // motion as well as the moving ones and hand over only once the motion
  // changes, a lag of several measurement sigmas.
  x[0] = x0[0];
  x[0].tail<3>().setZero();
  P[0].setZero();
  P[0].topLeftCorner<3, 3>() = P0[0].topLeftCorner<3, 3>() + I * q[0] * dt;
  // Moving: constant velocity over dt, white acceleration of spectral density q[j].
  Covariance F = Covariance::Identity();
  F.topRightCorner<3, 3>() = I * dt;
  for (int j = 1; j < kModels; ++j) {
    Covariance Q = Covariance::Zero();
    Q.topLeftCorner<3, 3>() = I * q[j] * dt * dt * dt / 3;
    Q.topRightCorner<3, 3>() = I * q[j] * dt * dt / 2;
    Q.bottomLeftCorner<3, 3>() = I * q[j] * dt * dt / 2;
    Q.bottomRightCorner<3, 3>() = I * q[j] * dt;
    x[j] = F * x0[j];
    P[j] = F * P0[j] * F.transpose() + Q;
  }
}

void RestOrMotionModels::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) {
  double log_likelihood[kModels];
  for (int j = 0; j < kModels; ++j) {
    const Eigen::Vector3d y = z - x[j].head<3>();
    const Eigen::Matrix3d S = P[j].topLeftCorner<3, 3>() + R;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(S);
    const Eigen::Matrix<double, 6, 3> K = ldlt.solve(P[j].topRows<3>()).transpose();
    x[j] += K * y;
    Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
    H.leftCols<3>().setIdentity();
    const Covariance IKH = Covariance::Identity() - K * H;
    P[j] = IKH * P[j] * IKH.transpose() + K * R * K.transpose();  // Joseph form: stays symmetric PSD
    P[j] = 0.5 * (P[j] + P[j].transpose());
    log_likelihood[j] = -0.5 * (y.dot(ldlt.solve(y)) + ldlt.vectorD().array().abs().log().sum());
  }
  double top = -INFINITY;
  for (int j = 0; j < kModels; ++j)
    if (predicted_mu[j] > 0) top = std::max(top, log_likelihood[j]);
  double w[kModels], sum = 0;
  for (int j = 0; j < kModels; ++j) sum += w[j] = predicted_mu[j] > 0 ? predicted_mu[j] * std::exp(log_likelihood[j] - top) : 0.0;
  // No model may vanish: another must be able to take over.
  const double floor = 1e-9;
  if (!steady) {  // two models, as first recorded: the same numbers as then
    for (int j : {0, 2}) mu[j] = std::clamp(std::isfinite(w[j] / sum) ? w[j] / sum : 0.5, floor, 1 - floor);
    mu[1] = 0;
    return;
  }
  double total = 0;
  for (int j = 0; j < kModels; ++j) total += mu[j] = std::max(std::isfinite(w[j] / sum) ? w[j] / sum : 1.0, floor);
  for (double& m : mu) m /= total;
}

void RestOrMotionModels::shift(const Eigen::Vector3d& d) {
  for (auto& s : x) s.head<3>() -= d;
}

Eigen::Matrix<double, 6, 1> RestOrMotionModels::estimate() const {
  State out = State::Zero();
  for (int j = 0; j < kModels; ++j) out += mu[j] * x[j];
  return out;
}

Eigen::Vector3d RestOrMotionModels::predicted_value() const {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int j = 0; j < kModels; ++j) out += predicted_mu[j] * x[j].head<3>();
  return out;
}

Eigen::Isometry3d MotionModelFilter::estimate() const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = position_.estimate().head<3>();
  out.linear() = exp_so3(rotation_.estimate().head<3>()) * reference_;
  return out;
}

Eigen::Isometry3d MotionModelFilter::filter(const Eigen::Isometry3d& measured, const Matrix6d& covariance, double t) {
  const Eigen::Matrix3d R_measured = Eigen::Quaterniond(measured.linear()).normalized().toRotationMatrix();
  const Eigen::Matrix3d position_covariance = covariance.topLeftCorner<3, 3>();
  const Eigen::Matrix3d rotation_covariance = covariance.bottomRightCorner<3, 3>();
  if (!primed_) {
    primed_ = true;
    t_ = t;
    reference_ = R_measured;
    position_.steady = params_.steady_position_q > 0;
    rotation_.steady = params_.steady_rotation_q > 0;
    position_.start(measured.translation(), position_covariance, params_.initial_speed);
    rotation_.start(Eigen::Vector3d::Zero(), rotation_covariance, params_.initial_angular_speed);
    return estimate();
  }
  const double dt = t - t_;
  if (!(dt > 0)) return estimate();
  t_ = t;
  const double p_switch = std::clamp(dt / params_.mean_mode_time, 0.0, 0.5);
  const double qp[3] = {params_.still_position_q, params_.steady_position_q, params_.moving_position_q};
  const double qr[3] = {params_.still_rotation_q, params_.steady_rotation_q, params_.moving_rotation_q};
  position_.predict(dt, qp, p_switch);
  rotation_.predict(dt, qr, p_switch);
  // The rotation vectors are relative to a reference rotation, moved onto
  // the prediction before the update and onto the estimate after it, so
  // that they stay small (an error state); re-expressed to first order.
  auto recentre = [&](const Eigen::Vector3d& theta) {
    reference_ = exp_so3(theta) * reference_;
    rotation_.shift(theta);
  };
  recentre(rotation_.predicted_value());
  position_.update(measured.translation(), position_covariance);
  rotation_.update(log_so3(R_measured * reference_.transpose()), rotation_covariance);
  recentre(rotation_.estimate().head<3>());
  return estimate();
}

std::optional<Eigen::Isometry3d> MotionModelFilter::predict(double t) const {
  if (!primed_) return std::nullopt;
  const double dt = std::max(0.0, t - t_);
  const auto p = position_.estimate(), r = rotation_.estimate();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = p.head<3>() + dt * p.tail<3>();
  out.linear() = exp_so3(r.head<3>() + dt * r.tail<3>()) * reference_;
  return out;
}

}  // namespace c3d::ar
