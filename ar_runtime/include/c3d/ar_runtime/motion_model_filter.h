#pragma once
// Smoothing a rig's pose without lag: interacting-multiple-model (IMM)
// Kalman filters of three models, on the position and, separately, on the
// rotation (a pen may turn without moving, or move without turning):
// - at rest: the value stays where it is (strong smoothing);
// - steady motion: constant velocity with a slow hand's or a swaying head's
//   accelerations (smooths a slow motion without trailing it);
// - manoeuvring: constant velocity with a writing hand's accelerations
//   (hardly any smoothing, no lag in a stroke or its reversal).
// Each frame the models' likelihoods of the measured pose say which one
// holds, so a still pen gets the first, a swaying head the second and a
// stroke the third within a frame or two. Without the steady model (as the
// filter was first recorded) a motion of about one measurement sigma per
// frame fitted neither of the other two, and the rest model, whose
// prediction is the sharpest, kept part of the weight and trailed it.
// The rotation is estimated on the manifold: a rotation vector
// relative to a reference rotation that is moved onto the estimate every
// frame (an error state), and an angular velocity in the world frame.
//
// The measurement noise is the pose's own covariance (pose_information.h:
// the corners' information scaled by the corner noise measured from the
// fits), so a tag seen face on is trusted more than one at a grazing angle,
// and depth less than the image plane. Times come from the frames.
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "c3d/ar_runtime/pose_information.h"

namespace c3d::ar {

struct MotionModelParams {
  /// The rest model: a random walk of this spectral density, position in
  /// m^2/s, rotation in rad^2/s. A device put down drifts by less than
  /// 0.1 mm and 0.01 degree in a second (a pen held still moves more: its
  /// drift makes the rest model fail and the moving one take over).
  double still_position_q = 1e-8;
  double still_rotation_q = 3e-8;
  /// The manoeuvring model: constant velocity with white acceleration of this
  /// spectral density, position in m^2/s^3, rotation in rad^2/s^3. A hand
  /// that writes reverses a 0.25 m/s stroke within some 50 ms (10 m/s^2; a
  /// twist at 5 rad/s within 0.1 s: 50 rad/s^2), q = a^2 * (1/30 s).
  double moving_position_q = 3.0;
  double moving_rotation_q = 80.0;
  /// The expected time a device stays at rest or in motion (seconds): the
  /// models' switching probability over a frame of dt seconds is dt / this.
  double mean_mode_time = 0.5;
  /// The velocity the first pose may have (m/s, rad/s, one standard
  /// deviation): a hand's range, so the first frames follow a moving device.
  double initial_speed = 1.0;
  double initial_angular_speed = 3.0;
  /// The steady model: constant velocity with white acceleration of this
  /// spectral density (m^2/s^3, rad^2/s^3); 0: no steady model (the filter
  /// as sessions recorded before it had). A hand tracing a 4 cm curve at
  /// 0.8 Hz accelerates at 1 m/s^2 (a head swaying by 2 cm at 0.5 Hz at
  /// 0.2 m/s^2), turning a pen by 10 degrees at 0.7 Hz at 3 rad/s^2:
  /// q = a^2 * (1/30 s). (Half that acceleration, tried first, trailed the
  /// pen's 0.8 m/s^2 curves by 1.5 sigma.)
  double steady_position_q = 1.0 / 30;
  double steady_rotation_q = 9.0 / 30;
  /// Each axis of the position its own models: the axis along which the
  /// measurement is least certain (for a tag, nearly the camera's ray:
  /// depth) and two across it, so that a stroke across the view manoeuvres
  /// across it while the depth, which a tag fixes ten to twenty times worse,
  /// stays with the rest or steady model. Off by default: on the
  /// continuous-motion loop it lowered the strokes' p95 by 5-9 % but raised
  /// their median by 13 % and the sinusoids' p95 by 9-32 % (a stroke is
  /// never quite across the ray, and the depth axis then sees part of its
  /// reversals; docs/ar.md).
  bool position_per_axis = false;
};

/// Three models of one D-vector (a position, one of its coordinates, or a
/// rotation vector): at rest, in steady motion and manoeuvring (both at
/// constant velocity, with small and large accelerations), and their
/// probabilities: one step of the IMM is predict, then update. The building
/// block of MotionModelFilter, public for its tests.
template <int D>
struct RestOrMotionModelsOf {
  static constexpr int kModels = 3;  // 0 at rest, 1 steady motion, 2 manoeuvring
  using Value = Eigen::Matrix<double, D, 1>;
  using ValueCovariance = Eigen::Matrix<double, D, D>;
  using State = Eigen::Matrix<double, 2 * D, 1>;  // value, rate
  using Covariance = Eigen::Matrix<double, 2 * D, 2 * D>;
  State x[kModels] = {State::Zero(), State::Zero(), State::Zero()};
  Covariance P[kModels] = {Covariance::Zero(), Covariance::Zero(), Covariance::Zero()};
  double mu[kModels] = {0.5, 0, 0.5};
  double predicted_mu[kModels] = {0.5, 0, 0.5};  // after the mixing, before the update
  /// Whether the steady model takes part (its probability stays 0 if not).
  bool steady = true;

  /// The models at z with that covariance, their rates unknown to `speed`
  /// (one sigma), equally likely.
  void start(const Value& z, const ValueCovariance& covariance, double speed);
  /// Mixes the models, then moves each over dt with its process noise q[j]
  /// (q[0] the rest model's random walk, q[1] and q[2] the moving models'
  /// accelerations). A model leaves for each other one with p_switch / (number of others).
  void predict(double dt, const double q[kModels], double p_switch);
  /// Corrects each model by a measurement z of covariance R and weighs them by their likelihoods.
  void update(const Value& z, const ValueCovariance& R);
  /// Subtracts d from both models' values (a change of reference).
  void shift(const Value& d);
  State estimate() const;
  Value predicted_value() const;
};
using RestOrMotionModels = RestOrMotionModelsOf<3>;

class MotionModelFilter {
 public:
  explicit MotionModelFilter(MotionModelParams params = {}) : params_(params) {}

  /// The filtered pose at t from a measured pose and its covariance over
  /// (position, rotation vector: a left perturbation in the world frame).
  /// The first measurement passes unchanged; a time not later than the
  /// previous one returns the previous estimate.
  Eigen::Isometry3d filter(const Eigen::Isometry3d& measured, const Matrix6d& covariance, double t);
  /// The estimate carried forward to time t at its velocities (for a frame
  /// shown later than it was taken, or a device missed for a frame).
  std::optional<Eigen::Isometry3d> predict(double t) const;
  /// The probabilities that the device moves and that it turns (either moving model).
  /// (per axis: the largest of the axes')
  double moving_probability() const;
  double turning_probability() const { return primed_ ? rotation_.mu[1] + rotation_.mu[2] : 0.0; }
  void reset() { primed_ = false; }
  bool primed() const { return primed_; }

 private:
  Eigen::Isometry3d estimate() const;

  /// The position, rate and mode probabilities per axis re-expressed on new
  /// axes (a small turn a frame: the cross-axis covariances are dropped).
  void turn_axes(const Eigen::Matrix3d& axes);
  Eigen::Vector3d position() const;
  Eigen::Vector3d velocity() const;

  MotionModelParams params_;
  bool primed_ = false;
  double t_ = 0;
  Eigen::Matrix3d reference_ = Eigen::Matrix3d::Identity();  // the rotation vectors are relative to it
  RestOrMotionModels position_, rotation_;
  // position_per_axis: the axes (columns, world frame) and each one's models.
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();
  RestOrMotionModelsOf<1> axis_[3];
};

}  // namespace c3d::ar
