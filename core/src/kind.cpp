#include "c3d/core/kind.h"

#include <array>

namespace c3d {

namespace {
constexpr std::array<std::string_view, kKindCount> kNames = {
    "point", "line",       "plane",  "circle", "ellipse", "sphere",
    "frame", "curvatures", "scalar", "curve",  "surface", "solid"};
}

std::string_view kind_name(Kind k) { return kNames[static_cast<int>(k)]; }

std::optional<Kind> kind_from_name(std::string_view name) {
  for (int i = 0; i < kKindCount; ++i)
    if (kNames[i] == name) return static_cast<Kind>(i);
  return std::nullopt;
}

std::string KindSet::describe() const {
  std::string out;
  int n = 0, total = 0;
  for (int i = 0; i < kKindCount; ++i)
    if (contains(static_cast<Kind>(i))) ++total;
  for (int i = 0; i < kKindCount; ++i) {
    if (!contains(static_cast<Kind>(i))) continue;
    if (n > 0) out += (n == total - 1) ? " or " : ", ";
    out += kNames[i];
    ++n;
  }
  return out;
}

}  // namespace c3d
