#pragma once
// Internal: the object references in a command's JSON, found through its
// operation's field types, so that a tool's steps can be checked and renamed.
#include <functional>

#include <nlohmann/json.hpp>

#include "c3d/core/operation.h"

namespace c3d {

/// Calls `visit` with every string of `command` that refers to an object (a
/// Ref, RefList or RefGrid entry, a RefOrName that is not one of its names)
/// and the field it belongs to. Values of the wrong shape are left for the
/// command parser to reject.
void for_each_reference(const OperationSpec& op, nlohmann::json& command,
                        const std::function<void(nlohmann::json& ref, const FieldSpec& field)>& visit);

}  // namespace c3d
