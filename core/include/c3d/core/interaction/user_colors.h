#pragma once
// Colours of users (seed 3.3.1: "each user's constructed points and objects
// get an unique color"). An object without its own `color` attribute is
// shown in its creator's (its `user` attribute's) colour.
#include <cstdint>
#include <string>

#include "c3d/core/object.h"

namespace c3d::interaction {

/// Number of distinct user colours; user N gets colour N modulo this.
inline constexpr int kUserColorCount = 8;

/// "#rrggbb" of a user: 0 red, 1 blue, 2 green, 3 orange, 4 purple, 5 cyan,
/// 6 brown, 7 pink, then again from red.
std::string user_color(int64_t user);

/// The colour an object is shown in: its `color` attribute if set, else its
/// creator's colour.
std::string display_color(const Attributes& a);

/// Highlight (the object nearest the pen) and selection overlay colours.
inline constexpr const char* kHighlightColor = "#ffffff";
inline constexpr const char* kSelectionColor = "#ffd700";

}  // namespace c3d::interaction
