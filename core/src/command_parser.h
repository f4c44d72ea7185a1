#pragma once
// Internal: checks a creating command against its OperationSpec and turns it
// into a Definition (fields typed, references resolved to slots).
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "c3d/core/object.h"

namespace c3d {

struct ReferenceTarget {
  int slot;
  Kind kind;
  /// The kinds it may be referenced as: its kind, or while it is undefined
  /// every kind its operation can produce (OperationSpec::results).
  KindSet may_be;
};
/// Finds a live object by id.
using ReferenceLookup = std::function<std::optional<ReferenceTarget>(const std::string&)>;

/// Parses one field's JSON value. Throws CommandError naming the field.
FieldValue parse_field(const FieldSpec& spec, const nlohmann::json& value,
                       const ReferenceLookup& lookup);

/// Checks that exactly one alternative of each one_of group is given and that
/// required fields are present. Throws CommandError.
void check_field_presence(const OperationSpec& op, const std::vector<FieldValue>& fields);

/// Parses the fields and attributes of a creating command (everything but
/// "id"). Throws CommandError for unknown keys, wrong types, bad references.
Definition parse_definition(const OperationSpec& op, const nlohmann::json& command,
                            const ReferenceLookup& lookup);

/// Parses the common attributes; updates only those present.
void parse_attributes(const nlohmann::json& command, Attributes& attributes);

/// True for [A-Za-z_][A-Za-z0-9_]* of at most 64 characters.
bool is_valid_id(const std::string& id);

/// Slots referenced by the fields, ascending and unique.
std::vector<int> referenced_slots(const std::vector<FieldValue>& fields);

/// "a JSON string", "a number", ... for messages.
std::string json_type_name(const nlohmann::json& j);

}  // namespace c3d
