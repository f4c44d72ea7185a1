#pragma once
// Internal: short constructors for the registry's field declarations.
#include "c3d/core/field.h"

namespace c3d::ops {

inline FieldSpec make_field(std::string name, FieldType type, KindSet kinds = {}) {
  FieldSpec f;
  f.name = std::move(name);
  f.type = type;
  f.kinds = kinds;
  return f;
}

inline FieldSpec ref(std::string name, KindSet kinds, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::Ref, kinds);
  f.help = std::move(help);
  return f;
}
inline FieldSpec ref_list(std::string name, KindSet kinds, int min, int max, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::RefList, kinds);
  f.min_count = min;
  f.max_count = max;
  f.help = std::move(help);
  return f;
}
inline FieldSpec ref_grid(std::string name, KindSet kinds, int min, int max, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::RefGrid, kinds);
  f.min_count = min;
  f.max_count = max;
  f.help = std::move(help);
  return f;
}
inline FieldSpec vec3(std::string name, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::Vec3);
  f.help = std::move(help);
  return f;
}
inline FieldSpec vec2(std::string name, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::Vec2);
  f.help = std::move(help);
  return f;
}
inline FieldSpec number(std::string name, double min, double max, bool min_exclusive,
                        std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::Number);
  f.min = min;
  f.max = max;
  f.min_exclusive = min_exclusive;
  f.help = std::move(help);
  return f;
}
inline FieldSpec positive(std::string name, std::string help = {}) {
  return number(std::move(name), 0, 1e6, true, std::move(help));
}
inline FieldSpec integer(std::string name, int64_t min, int64_t max, std::string help = {}) {
  FieldSpec f = make_field(std::move(name), FieldType::Integer);
  f.min = static_cast<double>(min);
  f.max = static_cast<double>(max);
  f.help = std::move(help);
  return f;
}
/// Marks a field optional (or member of a one_of group).
inline FieldSpec optional(FieldSpec f) {
  f.required = false;
  return f;
}
/// An optional field with the value that a command leaving it out gets.
inline FieldSpec defaulted(FieldSpec f, FieldValue value) {
  f.required = false;
  f.default_value = std::move(value);
  return f;
}
/// Marks a field changeable by `set`.
inline FieldSpec settable(FieldSpec f) {
  f.settable = true;
  return f;
}

inline constexpr KindSet kPoint{Kind::Point};
inline constexpr KindSet kLine{Kind::Line};
inline constexpr KindSet kPlane{Kind::Plane};
inline constexpr KindSet kCircle{Kind::Circle};

}  // namespace c3d::ops
