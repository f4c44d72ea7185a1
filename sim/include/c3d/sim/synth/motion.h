#pragma once
// The synthesizer's human-like motion. Reaching movements follow the minimum-jerk
// profile (Flash & Hogan 1985): s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, which
// starts and ends at rest; their durations grow with the square root of the
// distance (a Fitts-like law). The head turns towards a smoothed copy of the
// pen tip, lagging behind the hand.
#include <Eigen/Geometry>

#include "c3d/core/vec.h"

namespace c3d::sim::synth {

/// Position on the minimum-jerk path from a to b at fraction tau of its duration.
Vec3 minimum_jerk(const Vec3& a, const Vec3& b, double tau);

/// Duration (seconds) of a reach over `distance` metres at tempo 1.
double reach_duration(double distance);

/// Orientation of a device whose -z looks from `eye` at `target`, +y as close
/// to world +z as possible (an OpenGL camera: the HMD).
Eigen::Quaterniond look_at(const Vec3& eye, const Vec3& target);

/// Orientation of a pen held at `hand` whose tip (+x axis) is at `tip`.
Eigen::Quaterniond pen_orientation(const Vec3& hand, const Vec3& tip);

/// Orientation of a panel at `center` whose +z faces `eye`, +x as close to
/// world +x as possible.
Eigen::Quaterniond panel_facing(const Vec3& center, const Vec3& eye);

}  // namespace c3d::sim::synth
