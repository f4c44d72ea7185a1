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
  for (int j = 0; j < 2; ++j) {
    x[j].setZero();
    x[j].head<3>() = z;
    P[j].setZero();
    P[j].topLeftCorner<3, 3>() = covariance;
    P[j].bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * speed * speed;
  }
  mu[0] = mu[1] = 0.5;
}

void RestOrMotionModels::predict(double dt, const double q[2], double p_switch) {
  // Mixing: each model starts from the mixture its predecessors give it.
  const double pi[2][2] = {{1 - p_switch, p_switch}, {p_switch, 1 - p_switch}};
  State x0[2];
  Covariance P0[2];
  for (int j = 0; j < 2; ++j) {
    predicted_mu[j] = pi[0][j] * mu[0] + pi[1][j] * mu[1];
    const double w0 = pi[0][j] * mu[0] / predicted_mu[j], w1 = pi[1][j] * mu[1] / predicted_mu[j];
    x0[j] = w0 * x[0] + w1 * x[1];
    const State d0 = x[0] - x0[j], d1 = x[1] - x0[j];
    P0[j] = w0 * (P[0] + d0 * d0.transpose()) + w1 * (P[1] + d1 * d1.transpose());
  }
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // At rest: the value stays (a random walk of spectral density q[0]), the
  // rate is zero. A rest model with a rate of its own would follow a steady
  // motion as well as the moving one and hand over only once the motion
  // changes, a lag of several measurement sigmas.
  x[0] = x0[0];
  x[0].tail<3>().setZero();
  P[0].setZero();
  P[0].topLeftCorner<3, 3>() = P0[0].topLeftCorner<3, 3>() + I * q[0] * dt;
  // Moving: constant velocity over dt, white acceleration of spectral density q[1].
  Covariance F = Covariance::Identity();
  F.topRightCorner<3, 3>() = I * dt;
  Covariance Q = Covariance::Zero();
  Q.topLeftCorner<3, 3>() = I * q[1] * dt * dt * dt / 3;
  Q.topRightCorner<3, 3>() = I * q[1] * dt * dt / 2;
  Q.bottomLeftCorner<3, 3>() = I * q[1] * dt * dt / 2;
  Q.bottomRightCorner<3, 3>() = I * q[1] * dt;
  x[1] = F * x0[1];
  P[1] = F * P0[1] * F.transpose() + Q;
}

void RestOrMotionModels::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) {
  double log_likelihood[2];
  for (int j = 0; j < 2; ++j) {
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
  const double top = std::max(log_likelihood[0], log_likelihood[1]);
  double w[2], sum = 0;
  for (int j = 0; j < 2; ++j) sum += w[j] = predicted_mu[j] * std::exp(log_likelihood[j] - top);
  // Neither model may vanish: the other must be able to take over.
  for (int j = 0; j < 2; ++j) mu[j] = std::clamp(std::isfinite(w[j] / sum) ? w[j] / sum : 0.5, 1e-9, 1 - 1e-9);
}

void RestOrMotionModels::shift(const Eigen::Vector3d& d) {
  for (auto& s : x) s.head<3>() -= d;
}

Eigen::Matrix<double, 6, 1> RestOrMotionModels::estimate() const { return mu[0] * x[0] + mu[1] * x[1]; }

Eigen::Vector3d RestOrMotionModels::predicted_value() const {
  return predicted_mu[0] * x[0].head<3>() + predicted_mu[1] * x[1].head<3>();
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
    position_.start(measured.translation(), position_covariance, params_.initial_speed);
    rotation_.start(Eigen::Vector3d::Zero(), rotation_covariance, params_.initial_angular_speed);
    return estimate();
  }
  const double dt = t - t_;
  if (!(dt > 0)) return estimate();
  t_ = t;
  const double p_switch = std::clamp(dt / params_.mean_mode_time, 0.0, 0.5);
  const double qp[2] = {params_.still_position_q, params_.moving_position_q};
  const double qr[2] = {params_.still_rotation_q, params_.moving_rotation_q};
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
