#pragma once
// Fields of an operation: their declared types (FieldSpec) and the values a
// command gives them (FieldValue), parsed and checked once at the command.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "c3d/core/kind.h"
#include "c3d/core/vec.h"

namespace c3d {

enum class FieldType : uint8_t {
  Ref,        // id of an object of one of `kinds`
  RefList,    // [id, ...] with min_count..max_count entries
  RefGrid,    // [[id, ...], ...] rectangular, at least min_count per side
  RefOrName,  // id of an object, or one of `choices` (project's "xy")
  Vec3,       // [x, y, z], finite
  Vec2,       // [u, v], finite
  Number,     // finite double within [min, max] (min exclusive if min_exclusive)
  Integer,    // integer within [min, max]
  Bool,
  Text,       // one of `choices`, or any string if choices is empty
  NumberGrid, // [[w, ...], ...] finite positive numbers (weights)
};

/// A reference resolved at parse time to the slot of the referenced object.
struct Ref {
  int slot = -1;
  bool operator==(const Ref&) const = default;
};

/// Name chosen for a RefOrName field ("xy").
struct Name {
  std::string text;
  bool operator==(const Name&) const = default;
};

using FieldValue =
    std::variant<std::monostate, Ref, std::vector<Ref>, std::vector<std::vector<Ref>>, Name,
                 Vec3, Vec2, double, int64_t, bool, std::string, std::vector<std::vector<double>>>;

struct FieldSpec {
  std::string name;
  FieldType type;
  KindSet kinds;  // for references
  bool required = true;
  double min = -1e300, max = 1e300;
  bool min_exclusive = false;
  int min_count = 0, max_count = 1 << 20;
  std::vector<std::string> choices;
  bool settable = false;  // may be changed by `set`
  std::string help;
  /// The value an optional field has when a command leaves it out
  /// (std::monostate: none, its absence means something else, e.g. a circle
  /// given by a radius or by a point). Builders read it through BuildInputs,
  /// the PIP and the synthesizer from here: it is written only here.
  FieldValue default_value;
};


}  // namespace c3d
