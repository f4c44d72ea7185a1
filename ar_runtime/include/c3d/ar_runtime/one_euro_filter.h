#pragma once
// The One Euro filter (Casiez, Roussel, Vogel, CHI 2012): a low-pass filter
// whose cutoff rises with speed, so that a still pen does not jitter and a
// moving one does not lag. Time comes from the frames (seconds), never from
// a clock, so a run on a file is deterministic.
#include <optional>

#include <Eigen/Geometry>

#include "c3d/core/vec.h"

namespace c3d::ar {

struct OneEuroParams {
  double min_cutoff = 1.0;  // Hz: the cutoff at rest (lower: less jitter, more lag)
  double beta = 0.0;        // s/unit: how fast the cutoff rises with speed
  double d_cutoff = 1.0;    // Hz: the cutoff of the speed estimate
};

/// The smoothing factor of a first-order low-pass at `cutoff` Hz over `dt` s.
double one_euro_alpha(double cutoff, double dt);

/// One scalar signal.
class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroParams params = {}) : params_(params) {}
  /// The filtered value at time t. The first value passes unchanged; a time
  /// that is not later than the previous one returns the previous output.
  double filter(double value, double t);
  void reset() { last_.reset(); }

 private:
  OneEuroParams params_;
  struct State {
    double t, x, dx;
  };
  std::optional<State> last_;
};

/// A rigid pose: the position as a 3-vector (speed: its norm, m/s) and the
/// rotation by slerp (speed: the angular speed, rad/s), each with its own
/// parameters.
class PoseFilter {
 public:
  PoseFilter(OneEuroParams position = {}, OneEuroParams rotation = {})
      : position_params_(position), rotation_params_(rotation) {}
  Eigen::Isometry3d filter(const Eigen::Isometry3d& pose, double t);
  void reset() { last_.reset(); }

 private:
  OneEuroParams position_params_, rotation_params_;
  struct State {
    double t;
    Vec3 p;
    Eigen::Quaterniond q;
    double speed, angular_speed;
  };
  std::optional<State> last_;
};

}  // namespace c3d::ar
