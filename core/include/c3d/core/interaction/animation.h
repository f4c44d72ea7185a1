#pragma once
// Animation: a glued point's curve parameter or a slider's field running
// along its range at a set speed, back and forth or once. The value at a
// session time is a closed form of the start and that time (no step is
// accumulated), so the same sample times give the same values on every run;
// the interaction layer turns each sample time into a `set` of the value
// with the run's drag token (docs/interaction.md "Animation").
#include <optional>
#include <string>
#include <string_view>

namespace c3d::interaction {

enum class AnimationMode {
  Bounce,  // from the current value on, reversing at both ends, until stopped
  Once,    // from the start of the range to its end, then it stops
};
std::string_view animation_mode_name(AnimationMode m);  // "bounce", "once"
std::optional<AnimationMode> parse_animation_mode(std::string_view name);

/// One run: values from..to (from < to, in the field's unit: the curve's
/// parameter, m/rad, degrees), speed in units per second (> 0).
struct AnimationRun {
  double from = 0, to = 1;
  double speed = 1;
  AnimationMode mode = AnimationMode::Bounce;
  double start_t = 0;      // session time of the start
  double start_value = 0;  // value at start_t (Once: from)
  /// The distance already run at start_t, unfolded: start_value - from for a
  /// fresh run; a run whose speed changed (rebased) keeps its direction by it
  /// (Bounce: in [0, 2 (to - from)), beyond to - from it runs back).
  double start_offset = 0;

  /// The value at session time t >= start_t. Bounce: the run unfolded,
  /// d = start_offset + speed (t - start_t), reflected into the range with
  /// period 2 (to - from). Once: min(from + start_offset + speed (t - start_t), to).
  double value_at(double t) const;
  /// Once: whether the run has reached its end by t. Bounce never ends.
  bool finished_at(double t) const;
  /// The same run going on from session time t at another speed: its value
  /// and direction at t are this run's (value_at(t) equal to the bit), later
  /// values a closed form of t and the new speed. Throws c3d::Error for a
  /// speed that is not positive and finite.
  AnimationRun rebased(double t, double new_speed) const;
};

/// A run starting at `start_t` from `current` (clamped into the range; Once starts at `from`).
/// Throws c3d::Error for an empty or non-finite range or a speed that is not positive and finite.
AnimationRun make_animation_run(double from, double to, double speed, AnimationMode mode, double start_t,
                                double current);

}  // namespace c3d::interaction
