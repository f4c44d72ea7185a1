#pragma once
// An object of a construction: its definition (what the command said, with
// references resolved) and its evaluation (value or undefined reason). Both
// are immutable and shared, so undo can restore earlier versions exactly.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/field.h"
#include "c3d/core/operation.h"
#include "c3d/core/value.h"

namespace c3d {

struct Attributes {
  int64_t user = 0;
  int64_t layer = 0;
  bool visible = true;
  std::optional<std::string> color;  // "#rrggbb"; default: the creator's colour
  bool operator==(const Attributes&) const = default;
};

struct Definition {
  std::string id;
  const OperationSpec* op = nullptr;
  std::vector<FieldValue> fields;  // aligned with op->fields
  std::vector<int> inputs;         // referenced slots, ascending, unique
  Attributes attributes;
};

struct Evaluation {
  Kind kind;
  std::optional<Value> value;  // empty: undefined
  std::string reason;          // why it is undefined
  bool defined() const { return value.has_value(); }
};

/// A live object as the kernel's readers see it.
struct ObjectView {
  int slot;
  const Definition& definition;
  const Evaluation& evaluation;
};

}  // namespace c3d
