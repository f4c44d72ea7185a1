#include "c3d/ar_runtime/one_euro_filter.h"

#include <cmath>

namespace c3d::ar {

double one_euro_alpha(double cutoff, double dt) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff);
  return 1.0 / (1.0 + tau / dt);
}

double OneEuroFilter::filter(double value, double t) {
  if (!last_) {
    last_ = State{t, value, 0.0};
    return value;
  }
  const double dt = t - last_->t;
  if (!(dt > 0)) return last_->x;
  const double raw_dx = (value - last_->x) / dt;
  const double dx = last_->dx + one_euro_alpha(params_.d_cutoff, dt) * (raw_dx - last_->dx);
  const double cutoff = params_.min_cutoff + params_.beta * std::abs(dx);
  const double x = last_->x + one_euro_alpha(cutoff, dt) * (value - last_->x);
  last_ = State{t, x, dx};
  return x;
}

Eigen::Isometry3d PoseFilter::filter(const Eigen::Isometry3d& pose, double t) {
  const Vec3 p = pose.translation();
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (!last_) {
    last_ = State{t, p, q, 0.0, 0.0};
    return pose;
  }
  const double dt = t - last_->t;
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  if (!(dt > 0)) {
    out.linear() = last_->q.toRotationMatrix();
    out.translation() = last_->p;
    return out;
  }
  if (q.dot(last_->q) < 0) q.coeffs() = -q.coeffs();  // the nearer of q and -q
  // Position.
  const double raw_speed = (p - last_->p).norm() / dt;
  const double speed = last_->speed + one_euro_alpha(position_params_.d_cutoff, dt) * (raw_speed - last_->speed);
  const double a = one_euro_alpha(position_params_.min_cutoff + position_params_.beta * speed, dt);
  const Vec3 pf = last_->p + a * (p - last_->p);
  // Rotation.
  const double raw_w = last_->q.angularDistance(q) / dt;
  const double w = last_->angular_speed + one_euro_alpha(rotation_params_.d_cutoff, dt) * (raw_w - last_->angular_speed);
  const double b = one_euro_alpha(rotation_params_.min_cutoff + rotation_params_.beta * w, dt);
  const Eigen::Quaterniond qf = last_->q.slerp(b, q).normalized();
  last_ = State{t, pf, qf, speed, w};
  out.linear() = qf.toRotationMatrix();
  out.translation() = pf;
  return out;
}

}  // namespace c3d::ar
