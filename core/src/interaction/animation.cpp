#include "c3d/core/interaction/animation.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/errors.h"

namespace c3d::interaction {

std::string_view animation_mode_name(AnimationMode m) {
  return m == AnimationMode::Once ? "once" : "bounce";
}

std::optional<AnimationMode> parse_animation_mode(std::string_view name) {
  if (name == "bounce") return AnimationMode::Bounce;
  if (name == "once") return AnimationMode::Once;
  return std::nullopt;
}

namespace {

/// The unfolded distance run by t (Bounce: folded into one period).
double offset_at(const AnimationRun& r, double t) {
  const double d = r.start_offset + r.speed * std::max(0.0, t - r.start_t);
  return r.mode == AnimationMode::Once ? d : std::fmod(d, 2 * (r.to - r.from));
}

}  // namespace

double AnimationRun::value_at(double t) const {
  const double d = offset_at(*this, t);
  if (mode == AnimationMode::Once) return std::min(from + d, to);
  const double length = to - from;
  return d <= length ? from + d : to - (d - length);
}

bool AnimationRun::finished_at(double t) const {
  return mode == AnimationMode::Once && from + offset_at(*this, t) >= to;
}

AnimationRun AnimationRun::rebased(double t, double new_speed) const {
  if (!std::isfinite(new_speed) || !(new_speed > 0)) throw Error("an animation's speed must be positive and finite");
  AnimationRun r = *this;
  r.start_offset = offset_at(*this, t);
  r.start_value = value_at(t);
  r.start_t = std::max(t, start_t);
  r.speed = new_speed;
  return r;
}

AnimationRun make_animation_run(double from, double to, double speed, AnimationMode mode, double start_t,
                                double current) {
  if (!std::isfinite(from) || !std::isfinite(to) || !(from < to))
    throw Error("an animation needs a finite range with from < to");
  if (!std::isfinite(speed) || !(speed > 0)) throw Error("an animation's speed must be positive and finite");
  if (!std::isfinite(start_t)) throw Error("an animation's start time must be finite");
  AnimationRun r;
  r.from = from;
  r.to = to;
  r.speed = speed;
  r.mode = mode;
  r.start_t = start_t;
  r.start_value = mode == AnimationMode::Once ? from : std::clamp(std::isfinite(current) ? current : from, from, to);
  r.start_offset = r.start_value - from;
  return r;
}

}  // namespace c3d::interaction
