#include "c3d/ar_runtime/motion_model_filter.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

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

template <int D>
void RestOrMotionModelsOf<D>::start(const Value& z, const ValueCovariance& covariance, double speed) {
  for (int j = 0; j < kModels; ++j) {
    x[j].setZero();
    x[j].template head<D>() = z;
    P[j].setZero();
    P[j].template topLeftCorner<D, D>() = covariance;
    P[j].template bottomRightCorner<D, D>() = ValueCovariance::Identity() * speed * speed;
    mu[j] = j == 1 && !steady ? 0.0 : 1.0 / (steady ? 3 : 2);
  }
}

template <int D>
void RestOrMotionModelsOf<D>::predict(double dt, const double q[kModels], double p_switch) {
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
  const ValueCovariance I = ValueCovariance::Identity();
  // At rest: the value stays (a random walk of spectral density q[0]), the
  // rate is zero. A rest model with a rate of its own would follow a steady
  // motion as well as the moving ones and hand over only once the motion
  // changes, a lag of several measurement sigmas.
  x[0] = x0[0];
  x[0].template tail<D>().setZero();
  P[0].setZero();
  P[0].template topLeftCorner<D, D>() = P0[0].template topLeftCorner<D, D>() + I * q[0] * dt;
  // Moving: constant velocity over dt, white acceleration of spectral density q[j].
  Covariance F = Covariance::Identity();
  F.template topRightCorner<D, D>() = I * dt;
  for (int j = 1; j < kModels; ++j) {
    Covariance Q = Covariance::Zero();
    Q.template topLeftCorner<D, D>() = I * q[j] * dt * dt * dt / 3;
    Q.template topRightCorner<D, D>() = I * q[j] * dt * dt / 2;
    Q.template bottomLeftCorner<D, D>() = I * q[j] * dt * dt / 2;
    Q.template bottomRightCorner<D, D>() = I * q[j] * dt;
    x[j] = F * x0[j];
    P[j] = F * P0[j] * F.transpose() + Q;
  }
}

template <int D>
void RestOrMotionModelsOf<D>::update(const Value& z, const ValueCovariance& R) {
  double log_likelihood[kModels];
  for (int j = 0; j < kModels; ++j) {
    const Value y = z - x[j].template head<D>();
    const ValueCovariance S = P[j].template topLeftCorner<D, D>() + R;
    const Eigen::LDLT<ValueCovariance> ldlt(S);
    const Eigen::Matrix<double, 2 * D, D> K = ldlt.solve(P[j].template topRows<D>()).transpose();
    x[j] += K * y;
    Eigen::Matrix<double, D, 2 * D> H = Eigen::Matrix<double, D, 2 * D>::Zero();
    H.template leftCols<D>().setIdentity();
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

template <int D>
void RestOrMotionModelsOf<D>::shift(const Value& d) {
  for (auto& s : x) s.template head<D>() -= d;
}

template <int D>
typename RestOrMotionModelsOf<D>::State RestOrMotionModelsOf<D>::estimate() const {
  State out = State::Zero();
  for (int j = 0; j < kModels; ++j) out += mu[j] * x[j];
  return out;
}

template <int D>
typename RestOrMotionModelsOf<D>::Value RestOrMotionModelsOf<D>::predicted_value() const {
  Value out = Value::Zero();
  for (int j = 0; j < kModels; ++j) out += predicted_mu[j] * x[j].template head<D>();
  return out;
}

template struct RestOrMotionModelsOf<1>;
template struct RestOrMotionModelsOf<3>;

namespace {

/// The position's filter axes for a measurement of covariance R (columns,
/// world frame): first the direction R is least certain along (for a tag,
/// about the camera's ray), then two across it, turned as little as
/// possible from the previous axes (so that each axis keeps its models).
Eigen::Matrix3d axes_of(const Eigen::Matrix3d& R, const Eigen::Matrix3d* previous) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(R);
  Eigen::Vector3d first = eigen.eigenvectors().col(2), second = eigen.eigenvectors().col(1);
  if (!first.allFinite() || eigen.info() != Eigen::Success) return previous ? *previous : Eigen::Matrix3d::Identity();
  if (previous) {
    // A nearly isotropic R leaves the direction open: keep the old one.
    const double spread = eigen.eigenvalues()(2) - eigen.eigenvalues()(1);
    if (!(spread > 0.1 * eigen.eigenvalues()(2))) return *previous;
    if (first.dot(previous->col(0)) < 0) first = -first;
    second = previous->col(1);
  }
  second -= second.dot(first) * first;
  if (!(second.norm() > 1e-6)) second = first.unitOrthogonal();
  second.normalize();
  Eigen::Matrix3d out;
  out.col(0) = first.normalized();
  out.col(1) = second;
  out.col(2) = out.col(0).cross(second);
  return out;
}

}  // namespace

Eigen::Vector3d MotionModelFilter::position() const {
  if (!params_.position_per_axis) return position_.estimate().head<3>();
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) out += axis_[k].estimate()(0) * axes_.col(k);
  return out;
}

Eigen::Vector3d MotionModelFilter::velocity() const {
  if (!params_.position_per_axis) return position_.estimate().tail<3>();
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) out += axis_[k].estimate()(1) * axes_.col(k);
  return out;
}

double MotionModelFilter::moving_probability() const {
  if (!primed_) return 0.0;
  if (!params_.position_per_axis) return position_.mu[1] + position_.mu[2];
  double out = 0;
  for (const auto& a : axis_) out = std::max(out, a.mu[1] + a.mu[2]);
  return out;
}

void MotionModelFilter::turn_axes(const Eigen::Matrix3d& axes) {
  // Model j's value and rate as world vectors, and their (per-axis)
  // covariances, expressed on the new axes; only each axis's own 2x2 block kept.
  const Eigen::Matrix3d M = axes.transpose() * axes_;
  for (int j = 0; j < RestOrMotionModelsOf<1>::kModels; ++j) {
    Eigen::Vector3d value, rate;
    Eigen::Matrix3d vv = Eigen::Matrix3d::Zero(), vr = Eigen::Matrix3d::Zero(), rr = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) {
      value(k) = axis_[k].x[j](0);
      rate(k) = axis_[k].x[j](1);
      vv(k, k) = axis_[k].P[j](0, 0);
      vr(k, k) = axis_[k].P[j](0, 1);
      rr(k, k) = axis_[k].P[j](1, 1);
    }
    value = M * value;
    rate = M * rate;
    vv = M * vv * M.transpose();
    vr = M * vr * M.transpose();
    rr = M * rr * M.transpose();
    for (int k = 0; k < 3; ++k) {
      axis_[k].x[j] << value(k), rate(k);
      axis_[k].P[j] << vv(k, k), vr(k, k), vr(k, k), rr(k, k);
    }
  }
  axes_ = axes;
}

Eigen::Isometry3d MotionModelFilter::estimate() const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = position();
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
    axes_ = axes_of(position_covariance, nullptr);
    for (int k = 0; k < 3; ++k) {
      axis_[k].steady = position_.steady;
      const Eigen::Vector3d a = axes_.col(k);
      axis_[k].start(Eigen::Matrix<double, 1, 1>(a.dot(measured.translation())),
                     Eigen::Matrix<double, 1, 1>(a.dot(position_covariance * a)), params_.initial_speed);
    }
    rotation_.start(Eigen::Vector3d::Zero(), rotation_covariance, params_.initial_angular_speed);
    return estimate();
  }
  const double dt = t - t_;
  if (!(dt > 0)) return estimate();
  t_ = t;
  const double p_switch = std::clamp(dt / params_.mean_mode_time, 0.0, 0.5);
  const double qp[3] = {params_.still_position_q, params_.steady_position_q, params_.moving_position_q};
  const double qr[3] = {params_.still_rotation_q, params_.steady_rotation_q, params_.moving_rotation_q};
  if (params_.position_per_axis) {
    turn_axes(axes_of(position_covariance, &axes_));
    for (auto& a : axis_) a.predict(dt, qp, p_switch);
  } else {
    position_.predict(dt, qp, p_switch);
  }
  rotation_.predict(dt, qr, p_switch);
  // The rotation vectors are relative to a reference rotation, moved onto
  // the prediction before the update and onto the estimate after it, so
  // that they stay small (an error state); re-expressed to first order.
  auto recentre = [&](const Eigen::Vector3d& theta) {
    reference_ = exp_so3(theta) * reference_;
    rotation_.shift(theta);
  };
  recentre(rotation_.predicted_value());
  if (params_.position_per_axis) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = axes_.col(k);
      axis_[k].update(Eigen::Matrix<double, 1, 1>(a.dot(measured.translation())),
                      Eigen::Matrix<double, 1, 1>(a.dot(position_covariance * a)));
    }
  } else {
    position_.update(measured.translation(), position_covariance);
  }
  rotation_.update(log_so3(R_measured * reference_.transpose()), rotation_covariance);
  recentre(rotation_.estimate().head<3>());
  return estimate();
}

std::optional<Eigen::Isometry3d> MotionModelFilter::predict(double t) const {
  if (!primed_) return std::nullopt;
  const double dt = std::max(0.0, t - t_);
  const auto r = rotation_.estimate();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = position() + dt * velocity();
  out.linear() = exp_so3(r.head<3>() + dt * r.tail<3>()) * reference_;
  return out;
}

}  // namespace c3d::ar
