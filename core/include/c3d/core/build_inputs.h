#pragma once
// What a builder sees: the object's field values with references resolved to
// the referenced objects' current values, and the object's previous value
// (for intersections that follow their branch).
#include <string_view>
#include <vector>

#include "c3d/core/errors.h"
#include "c3d/core/field.h"
#include "c3d/core/operation.h"
#include "c3d/core/value.h"

namespace c3d {

struct Definition;
/// The definition of the object in a slot, or null.
using DefinitionOf = std::function<const Definition*(int slot)>;

class BuildInputs {
 public:
  using Resolver = std::function<const Value*(int slot)>;
  using IdOf = std::function<std::string(int slot)>;

  BuildInputs(const OperationSpec& op, const std::vector<FieldValue>& fields, Resolver resolve,
              IdOf id_of, const Value* previous)
      : op_(op), fields_(fields), resolve_(std::move(resolve)), id_of_(std::move(id_of)),
        previous_(previous) {}

  const OperationSpec& op() const { return op_; }
  /// The fields as the command gave them (aligned with op().fields).
  const std::vector<FieldValue>& fields() const { return fields_; }
  /// Whether the command gives the field (a default does not count).
  bool has(std::string_view field) const;
  /// The field's value: the command's, else the field's default value.
  const FieldValue& raw(std::string_view field) const;

  /// The referenced object's value; throws Undefined if that object is
  /// undefined ("its input 'A' is undefined").
  const Value& ref(std::string_view field) const;
  std::vector<const Value*> refs(std::string_view field) const;
  std::vector<std::vector<const Value*>> ref_grid(std::string_view field) const;
  std::string ref_id(std::string_view field) const;

  double number(std::string_view field) const;
  int64_t integer(std::string_view field) const;
  Vec3 vec3(std::string_view field) const;
  Vec2 vec2(std::string_view field) const;
  const std::string& text(std::string_view field) const;
  const Name* name(std::string_view field) const;  // null if the field holds a reference
  const std::vector<std::vector<double>>& number_grid(std::string_view field) const;

  /// For operations that trace part of the construction (a locus: see
  /// ops/driver_trace.h): the definition and the current value (null if
  /// undefined) of any slot they read.
  void set_definitions(DefinitionOf definition_of) { definition_of_ = std::move(definition_of); }
  const Definition* definition_of(int slot) const {
    return definition_of_ ? definition_of_(slot) : nullptr;
  }
  const Value* value_of(int slot) const { return resolve_(slot); }
  std::string id_of(int slot) const { return id_of_(slot); }

  /// The object's value before this evaluation, if it had one.
  const Value* previous() const { return previous_; }

  template <class T>
  const T& ref_as(std::string_view field) const {
    return std::get<T>(ref(field));
  }

 private:
  const Value& resolve(Ref r) const;
  const OperationSpec& op_;
  const std::vector<FieldValue>& fields_;
  Resolver resolve_;
  IdOf id_of_;
  const Value* previous_;
  DefinitionOf definition_of_;
};

}  // namespace c3d
