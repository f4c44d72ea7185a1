#include "c3d/core/interaction/user_colors.h"

namespace c3d::interaction {

std::string user_color(int64_t user) {
  static const char* const kColors[kUserColorCount] = {
      "#d62728",  // red
      "#1f77b4",  // blue
      "#2ca02c",  // green
      "#ff7f0e",  // orange
      "#9467bd",  // purple
      "#17becf",  // cyan
      "#8c564b",  // brown
      "#e377c2",  // pink
  };
  const int64_t i = ((user % kUserColorCount) + kUserColorCount) % kUserColorCount;
  return kColors[i];
}

std::string display_color(const Attributes& a) { return a.color ? *a.color : user_color(a.user); }

}  // namespace c3d::interaction
