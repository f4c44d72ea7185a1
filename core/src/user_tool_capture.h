#pragma once
// Internal: a define_tool command that selects inputs and outputs of the live
// construction, turned into the self-contained steps form (user_tool.h).
#include <nlohmann/json.hpp>

#include "c3d/core/object.h"

namespace c3d {

class Construction;

/// `command` gives "inputs" and "outputs" as ids of live objects; the result
/// has the same name and help, the inputs with their current kinds, and as
/// steps the commands of every object the outputs are made from down to the
/// inputs, in creation order. Throws CommandError if an output is not made
/// from the inputs alone (it names the object that is not an input).
nlohmann::json capture_user_tool(const Construction& c, const nlohmann::json& command);

/// The command that would make `v` again, with its references as ids
/// (attributes left out).
nlohmann::json command_of(const Construction& c, const ObjectView& v);

}  // namespace c3d
