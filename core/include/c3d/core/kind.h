#pragma once
// The kinds of objects of the construction language (construction.md's
// output table) and sets of them, used by the registry to type references.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace c3d {

enum class Kind : uint8_t {
  Point,
  Line,
  Plane,
  Circle,
  Ellipse,
  Sphere,
  Frame,
  Curvatures,
  Scalar,
  Curve,
  Surface,
  Solid,
};
inline constexpr int kKindCount = 12;

std::string_view kind_name(Kind k);
std::optional<Kind> kind_from_name(std::string_view name);

/// A set of kinds as a bit mask.
class KindSet {
 public:
  constexpr KindSet() = default;
  constexpr KindSet(std::initializer_list<Kind> kinds) {
    for (Kind k : kinds) bits_ |= bit(k);
  }
  static constexpr KindSet all() {
    KindSet s;
    s.bits_ = (1u << kKindCount) - 1;
    return s;
  }
  constexpr bool contains(Kind k) const { return bits_ & bit(k); }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr KindSet operator|(KindSet o) const {
    KindSet s;
    s.bits_ = bits_ | o.bits_;
    return s;
  }
  constexpr bool intersects(KindSet o) const { return (bits_ & o.bits_) != 0; }
  /// "a curve, circle or line" style list for messages.
  std::string describe() const;

 private:
  static constexpr uint32_t bit(Kind k) { return 1u << static_cast<int>(k); }
  uint32_t bits_ = 0;
};

/// Kinds usable where the language says "curve": they all have a CurveGeometry.
inline constexpr KindSet kCurveKinds{Kind::Curve, Kind::Line, Kind::Circle, Kind::Ellipse};
/// Kinds with a surface to stand on (a solid through its faces).
inline constexpr KindSet kSurfaceKinds{Kind::Surface, Kind::Plane, Kind::Sphere, Kind::Solid};

}  // namespace c3d
