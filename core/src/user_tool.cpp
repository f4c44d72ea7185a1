#include "c3d/core/user_tool.h"

#include <algorithm>
#include <map>
#include <set>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"
#include "c3d/core/operation_registry.h"
#include "command_parser.h"
#include "user_tool_references.h"

namespace c3d {

using nlohmann::json;

namespace {

/// Keys a step of a tool may carry besides its operation's fields. user,
/// layer and visible are the application's, not the step's.
constexpr const char* kStepAttributes[] = {"op", "id", "color"};

const json& member(const json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) throw CommandError(std::string("define_tool: missing field '") + key + "'");
  return *it;
}

}  // namespace

std::string check_tool_name(const json& command, const OperationRegistry& registry, const ToolLookup& known) {
  const json& name = member(command, "name");
  if (!name.is_string()) throw CommandError("define_tool: field 'name': expected a string");
  const std::string n = name.get<std::string>();
  if (!is_valid_id(n))
    throw CommandError("define_tool: invalid tool name '" + n +
                       "': a name is a letter or _ followed by letters, digits or _ (at most 64)");
  if (registry.find(n) || is_editing_op(n) || n == "define_tool")
    throw CommandError("define_tool: '" + n + "' is a built-in operation; choose another name for the tool");
  if (known(n)) throw CommandError("define_tool: a tool named '" + n + "' is already defined");
  return n;
}

namespace {

ToolInput input_of(const json& j, std::size_t index) {
  const std::string where = "define_tool: input " + std::to_string(index + 1);
  if (!j.is_object() || !j.contains("id") || !j["id"].is_string() || !j.contains("kind"))
    throw CommandError(where + ": expected {\"id\": ..., \"kind\": ...}");
  ToolInput in;
  in.id = j["id"].get<std::string>();
  if (!is_valid_id(in.id)) throw CommandError(where + ": invalid id '" + in.id + "'");
  // An application names its inputs as fields, beside the common ones.
  for (const char* reserved : {"op", "id", "user", "layer", "visible", "color"})
    if (in.id == reserved)
      throw CommandError(where + ": '" + in.id + "' cannot name an input (an application has a field '" + in.id +
                         "' of its own); rename the object");
  const json kinds = j["kind"].is_array() ? j["kind"] : json::array({j["kind"]});
  if (kinds.empty()) throw CommandError(where + " ('" + in.id + "'): 'kind' lists no kind");
  for (const auto& k : kinds) {
    const auto kind = k.is_string() ? kind_from_name(k.get<std::string>()) : std::nullopt;
    if (!kind) throw CommandError(where + " ('" + in.id + "'): " + k.dump() + " is not a kind of construction.md");
    in.kinds = in.kinds | KindSet{*kind};
    in.kind_names.push_back(k.get<std::string>());
  }
  return in;
}

/// The tool as an operation (UserTool::op).
std::shared_ptr<const OperationSpec> operation_of(const UserTool& tool, const OperationRegistry& registry) {
  auto op = std::make_shared<OperationSpec>();
  op->name = tool.name;
  op->title = tool.name;
  std::replace(op->title.begin(), op->title.end(), '_', ' ');
  op->menu = Menu::Tools;
  for (const auto& s : tool.steps)
    if (s["id"] == tool.outputs.front()) op->result = registry.find(s["op"].get<std::string>())->result;
  for (const auto& in : tool.inputs) {
    FieldSpec f;
    f.name = in.id;
    f.type = FieldType::Ref;
    f.kinds = in.kinds;
    f.help = "input " + in.id;
    op->fields.push_back(std::move(f));
  }
  std::string outputs;
  for (const auto& o : tool.outputs) outputs += (outputs.empty() ? "" : ", ") + o;
  op->help = !tool.help.empty() ? tool.help
                                : "User tool: makes " + outputs + " from " + inputs_text(tool) + ".";
  return op;
}

}  // namespace

std::string inputs_text(const UserTool& tool) {
  std::string s;
  for (const auto& in : tool.inputs) s += (s.empty() ? "" : ", ") + in.id + " (a " + in.kinds.describe() + ")";
  return s;
}

json UserTool::to_command() const {
  json inputs_json = json::array();
  for (const auto& in : inputs)
    inputs_json.push_back({{"id", in.id},
                           {"kind", in.kind_names.size() == 1 ? json(in.kind_names[0]) : json(in.kind_names)}});
  json out = {{"op", "define_tool"}, {"name", name}};
  if (!help.empty()) out["help"] = help;
  out["inputs"] = std::move(inputs_json);
  out["steps"] = steps;
  out["outputs"] = outputs;
  return out;
}

std::string applied_step_id(const UserTool& tool, const std::string& app_id, const std::string& step) {
  if (tool.outputs.size() == 1 && tool.outputs[0] == step) return app_id;
  return app_id + "_" + step;
}

std::vector<json> expand_user_tool(const UserTool& tool, const OperationRegistry& registry,
                                   const std::string& app_id, const std::vector<std::string>& inputs,
                                   const json& attributes) {
  std::map<std::string, std::string> rename;
  for (std::size_t i = 0; i < tool.inputs.size() && i < inputs.size(); ++i) rename[tool.inputs[i].id] = inputs[i];
  for (const auto& s : tool.steps) {
    const std::string id = s["id"].get<std::string>();
    rename[id] = applied_step_id(tool, app_id, id);
  }
  const bool visible = attributes.value("visible", true);
  std::vector<json> out;
  for (const auto& s : tool.steps) {
    json step = s;
    const OperationSpec& op = *registry.find(step["op"].get<std::string>());
    for_each_reference(op, step, [&](json& ref, const FieldSpec&) {
      if (auto it = rename.find(ref.get<std::string>()); it != rename.end()) ref = it->second;
    });
    const std::string local = step["id"].get<std::string>();
    step["id"] = rename[local];
    for (const char* key : {"user", "layer", "color"})
      if (attributes.contains(key)) step[key] = attributes[key];
    const bool output = std::find(tool.outputs.begin(), tool.outputs.end(), local) != tool.outputs.end();
    if (!output || !visible) step["visible"] = false;
    out.push_back(std::move(step));
  }
  return out;
}

UserTool parse_user_tool(const json& command, const OperationRegistry& registry, const ToolLookup& known) {
  if (!command.is_object()) throw CommandError("define_tool: a command must be a JSON object");
  for (auto it = command.begin(); it != command.end(); ++it)
    if (it.key() != "op" && it.key() != "name" && it.key() != "help" && it.key() != "inputs" &&
        it.key() != "steps" && it.key() != "outputs" && it.key() != "user")
      throw CommandError("define_tool: unknown field '" + it.key() +
                         "' (its fields: name, inputs, steps, outputs, help)");
  UserTool tool;
  tool.name = check_tool_name(command, registry, known);
  const std::string where = "tool '" + tool.name + "'";
  if (command.contains("help")) {
    if (!command["help"].is_string()) throw CommandError(where + ": field 'help': expected a string");
    tool.help = command["help"].get<std::string>();
  }
  const json& inputs = member(command, "inputs");
  if (!inputs.is_array() || inputs.empty())
    throw CommandError(where + ": field 'inputs': expected a non-empty list of inputs");
  // Which inputs each id (input or step) is made from.
  std::map<std::string, std::set<std::string>> made_from;
  std::map<std::string, const ToolInput*> input_by_id;
  for (std::size_t i = 0; i < inputs.size(); ++i) tool.inputs.push_back(input_of(inputs[i], i));
  for (const auto& in : tool.inputs) {
    if (made_from.count(in.id)) throw CommandError(where + ": the input '" + in.id + "' is listed twice");
    made_from[in.id] = {in.id};
    input_by_id[in.id] = &in;
  }

  const json& steps = member(command, "steps");
  if (!steps.is_array() || steps.empty())
    throw CommandError(where + ": field 'steps': expected a non-empty list of commands");
  // Work list: a step that applies an earlier tool is replaced by that tool's steps.
  std::vector<json> pending(steps.rbegin(), steps.rend());
  while (!pending.empty()) {
    json step = std::move(pending.back());
    pending.pop_back();
    if (!step.is_object() || !step.contains("op") || !step["op"].is_string())
      throw CommandError(where + ": every step must be a command with \"op\"");
    if (!step.contains("id") || !step["id"].is_string())
      throw CommandError(where + ": the step " + step.dump() + " has no \"id\" (steps are named so outputs can name them)");
    const std::string op_name = step["op"].get<std::string>();
    const std::string id = step["id"].get<std::string>();
    const std::string at = where + ", step '" + id + "' (" + op_name + ")";
    if (!is_valid_id(id)) throw CommandError(at + ": invalid id '" + id + "'");
    if (made_from.count(id)) throw CommandError(at + ": the id '" + id + "' is used twice in the tool");
    if (op_name == tool.name) throw CommandError(at + ": a tool cannot use itself");
    if (op_name == "define_tool" || is_editing_op(op_name))
      throw CommandError(at + ": a tool's steps make objects; '" + op_name + "' is not allowed in it");
    auto source = [&](const std::string& ref) -> const std::set<std::string>& {
      auto it = made_from.find(ref);
      if (it == made_from.end())
        throw CommandError(at + ": '" + ref + "' is neither an input of the tool nor an earlier step");
      return it->second;
    };
    const OperationSpec* op = registry.find(op_name);
    if (!op) {
      const UserTool* inner = known(op_name);
      if (!inner) throw CommandError(at + ": no operation or tool is called '" + op_name + "'");
      for (auto it = step.begin(); it != step.end(); ++it)
        if (it.key() != "op" && it.key() != "id" && it.key() != "color" && it.key() != "user" &&
            it.key() != "layer" && it.key() != "visible" && !inner->op->field(it.key()))
          throw CommandError(at + ": unknown field '" + it.key() + "' (the tool's inputs: " +
                             inputs_text(*inner) + ")");
      std::vector<std::string> names;
      for (std::size_t i = 0; i < inner->inputs.size(); ++i) {
        const auto arg = step.find(inner->inputs[i].id);
        if (arg == step.end() || !arg->is_string())
          throw CommandError(at + ": missing input '" + inner->inputs[i].id + "' (the id of a " +
                             inner->inputs[i].kinds.describe() + ")");
        const std::string ref = arg->get<std::string>();
        source(ref);
        if (auto in = input_by_id.find(ref); in != input_by_id.end()) {
          bool fits = false;
          for (const auto& k : in->second->kind_names) fits |= inner->inputs[i].kinds.contains(*kind_from_name(k));
          if (!fits)
            throw CommandError(at + ": input " + std::to_string(i + 1) + " of '" + op_name + "' takes a " +
                               inner->inputs[i].kinds.describe() + ", and '" + ref + "' is not one");
        }
        names.push_back(ref);
      }
      const std::vector<json> copied = expand_user_tool(*inner, registry, id, names, json::object());
      for (auto it = copied.rbegin(); it != copied.rend(); ++it) {
        json s = *it;
        s.erase("visible");
        pending.push_back(std::move(s));
      }
      continue;
    }
    for (auto it = step.begin(); it != step.end(); ++it) {
      const bool attribute = std::any_of(std::begin(kStepAttributes), std::end(kStepAttributes),
                                         [&](const char* k) { return it.key() == k; });
      if (!attribute && !op->field(it.key()) && it.key() != "user" && it.key() != "layer" && it.key() != "visible")
        throw CommandError(at + ": unknown field '" + it.key() + "' for op '" + op_name + "'");
    }
    step.erase("user");
    step.erase("layer");
    step.erase("visible");
    std::set<std::string> from;
    for_each_reference(*op, step, [&](json& ref, const FieldSpec& field) {
      const std::string name = ref.get<std::string>();
      const auto& s = source(name);
      from.insert(s.begin(), s.end());
      if (auto in = input_by_id.find(name); in != input_by_id.end()) {
        const FieldSpec* f = &field;
        if (!f->kinds.empty()) {
          bool fits = false;
          for (const auto& k : in->second->kind_names) fits |= f->kinds.contains(*kind_from_name(k));
          if (!fits)
            throw CommandError(at + ": field '" + f->name + "' takes a " + f->kinds.describe() + ", and the input '" +
                               name + "' is declared a " + in->second->kinds.describe());
        }
      }
    });
    made_from[id] = std::move(from);
    tool.steps.push_back(std::move(step));
  }

  const json& outputs = member(command, "outputs");
  if (!outputs.is_array() || outputs.empty())
    throw CommandError(where + ": field 'outputs': expected a non-empty list of step ids");
  std::set<std::string> used_inputs;
  for (const auto& o : outputs) {
    if (!o.is_string()) throw CommandError(where + ": field 'outputs': expected step ids");
    const std::string id = o.get<std::string>();
    if (input_by_id.count(id))
      throw CommandError(where + ": the output '" + id + "' is an input; a tool's outputs are made by its steps");
    auto it = made_from.find(id);
    if (it == made_from.end()) throw CommandError(where + ": the output '" + id + "' is not a step of the tool");
    if (std::find(tool.outputs.begin(), tool.outputs.end(), id) != tool.outputs.end())
      throw CommandError(where + ": the output '" + id + "' is listed twice");
    if (it->second.empty())
      throw CommandError(where + ": the output '" + id +
                         "' does not depend on any input (it would be the same object wherever the tool is applied)");
    used_inputs.insert(it->second.begin(), it->second.end());
    tool.outputs.push_back(id);
  }
  for (const auto& in : tool.inputs)
    if (!used_inputs.count(in.id))
      throw CommandError(where + ": the input '" + in.id + "' is not used by any output");

  // Keep only the steps some output needs (walking back from the outputs).
  std::set<std::string> needed(tool.outputs.begin(), tool.outputs.end());
  for (auto it = tool.steps.rbegin(); it != tool.steps.rend(); ++it) {
    if (!needed.count((*it)["id"].get<std::string>())) continue;
    for_each_reference(*registry.find((*it)["op"].get<std::string>()), *it,
                       [&](json& ref, const FieldSpec&) { needed.insert(ref.get<std::string>()); });
  }
  std::erase_if(tool.steps, [&](const json& s) { return !needed.count(s["id"].get<std::string>()); });
  tool.op = operation_of(tool, registry);
  return tool;
}

}  // namespace c3d
