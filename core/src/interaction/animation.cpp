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

double AnimationRun::value_at(double t) const {
  const double elapsed = std::max(0.0, t - start_t);
  if (mode == AnimationMode::Once) return std::min(from + speed * elapsed, to);
  const double length = to - from;
  const double phase = std::fmod(start_value - from + speed * elapsed, 2 * length);
  return phase <= length ? from + phase : to - (phase - length);
}

bool AnimationRun::finished_at(double t) const {
  return mode == AnimationMode::Once && from + speed * std::max(0.0, t - start_t) >= to;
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
  return r;
}

}  // namespace c3d::interaction
