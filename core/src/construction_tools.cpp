// The construction's user tools: define_tool adds one, and a command whose op
// names a tool applies it (user_tool.h, docs/language.md "User tools").
#include <algorithm>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"
#include "command_parser.h"
#include "user_tool_capture.h"

namespace c3d {

using nlohmann::json;

const UserTool* Construction::find_tool(std::string_view name) const {
  for (const auto& t : tools_)
    if (t->name == name) return t.get();
  return nullptr;
}

std::vector<const UserTool*> Construction::tools() const {
  std::vector<const UserTool*> out;
  for (const auto& t : tools_) out.push_back(t.get());
  return out;
}

CommandOutcome Construction::define_tool(const json& command) {
  const ToolLookup known = [this](const std::string& n) { return find_tool(n); };
  // Without "steps" the inputs and outputs select part of this construction.
  const bool selects = !command.contains("steps");
  if (selects) {
    for (auto it = command.begin(); it != command.end(); ++it)
      if (it.key() != "op" && it.key() != "name" && it.key() != "help" && it.key() != "inputs" &&
          it.key() != "outputs" && it.key() != "user")
        throw CommandError("define_tool: unknown field '" + it.key() +
                           "' (its fields: name, inputs, outputs, help; or inputs with kinds, steps, outputs)");
    // The name first, so that a clash is reported as such and not as a selection problem.
    check_tool_name(command, registry_, known);
  }
  auto tool = std::make_shared<UserTool>(
      parse_user_tool(selects ? capture_user_tool(*this, command) : command, registry_, known));
  tools_.push_back(std::move(tool));
  return {};
}

CommandOutcome Construction::apply_tool(const json& command, const UserTool& tool) {
  const std::string where = "tool '" + tool.name + "'";
  // The tool's inputs are fields of its operation, checked like a built-in's.
  ReferenceLookup lookup = [this](const std::string& id) { return reference_target(id); };
  Definition parsed;
  try {
    parsed = parse_definition(*tool.op, command, lookup);
  } catch (const CommandError& e) {
    throw CommandError(where + ": " + e.what() + " (its inputs: " + inputs_text(tool) + ")");
  }
  std::vector<std::string> inputs;
  for (const FieldValue& f : parsed.fields) inputs.push_back(slot_ids_[std::get<Ref>(f).slot]);
  int64_t auto_id = auto_id_;
  std::string app_id;
  if (auto it = command.find("id"); it != command.end()) {
    if (!it->is_string()) throw CommandError("field 'id': expected a string");
    app_id = it->get<std::string>();
    if (!is_valid_id(app_id))
      throw CommandError("invalid id '" + app_id +
                         "': ids are a letter or _ followed by letters, digits or _ (at most 64)");
  } else {
    do app_id = "obj" + std::to_string(++auto_id);
    while (live_ids_.count(app_id));
  }
  json attr = json::object();
  for (const char* key : {"user", "layer", "visible", "color"})
    if (command.contains(key)) attr[key] = command[key];
  HistoryEntry entry{{}, auto_id_, auto_id_};
  CommandOutcome outcome;
  for (const json& step : expand_user_tool(tool, registry_, app_id, inputs, attr)) {
    try {
      outcome.ids.push_back(create_into(step, *registry_.find(step["op"].get<std::string>()), entry, auto_id));
    } catch (const CommandError& e) {
      discard_created(entry);
      throw CommandError(where + ", step '" + step["id"].get<std::string>() + "' (" +
                         step["op"].get<std::string>() + "): " + e.what());
    }
  }
  outcome.id = applied_step_id(tool, app_id, tool.outputs.front());
  entry.auto_id_after = auto_id;
  auto_id_ = auto_id;
  commit(std::move(entry));
  return outcome;
}

}  // namespace c3d
