#pragma once
// Internal: what the files of the student's gestures share (student.cpp,
// student_pip.cpp, student_create.cpp, student_edit.cpp).
#include <string>

#include "c3d/core/interaction/pip_layout.h"

namespace c3d::sim::synth::detail {

/// How often the student tries a gesture (a press, a pointing) before the
/// script fails: a noisy pen may miss.
inline constexpr int kAttempts = 3;

/// The slider of a field, or null.
inline const interaction::SliderSpec* slider_of(const std::string& field) {
  for (const interaction::SliderSpec& s : interaction::slider_specs())
    if (s.field == field) return &s;
  return nullptr;
}

}  // namespace c3d::sim::synth::detail
