// The student's user tools: a tool saved from the PIP's Tools menu (inputs,
// then outputs, selected by pointing) and applied with its button.
#include "c3d/core/errors.h"
#include "c3d/core/interaction/input_mapping.h"
#include "synth/student.h"

namespace c3d::sim::synth::detail {

using nlohmann::ordered_json;

void Student::define_tool(const ScriptCommand& sc, int64_t user) {
  const ordered_json& cmd = sc.command;
  if (cmd.contains("steps"))
    fail(sc.line, "a tool given by its steps cannot be made with pen and PIP: build its steps, then define it "
                  "by its inputs and outputs");
  std::vector<std::string> inputs, outputs;
  for (const auto& id : cmd.at("inputs")) inputs.push_back(session_id(sc.line, id.get<std::string>()));
  for (const auto& id : cmd.at("outputs")) outputs.push_back(session_id(sc.line, id.get<std::string>()));
  reference_.apply(nlohmann::json(cmd));
  deselect(user);
  select(sc.line, user, inputs);
  press(user, "tool:inputs");
  select(sc.line, user, outputs);
  const std::size_t before = p_.result().command_records.size(), tools = session().tools().size();
  press(user, "tool:save");
  if (issued_since(before) != 1 || session().tools().size() != tools + 1)
    fail(sc.line, "pressing 'save tool' saved no tool: " + layer().view(user).status);
  const UserTool& made = *session().tools().back();
  if (made.steps.size() != reference_.tools().back()->steps.size())
    fail(sc.line, "internal: the tool saved from the PIP has " + std::to_string(made.steps.size()) +
                      " steps, the script's " + std::to_string(reference_.tools().back()->steps.size()));
  tool_names_[cmd["name"].get<std::string>()] = made.name;
  check(sc.line, "");
}

void Student::apply_tool(const ScriptCommand& sc, int64_t user, const UserTool& script_tool) {
  const ordered_json& cmd = sc.command;
  const std::string name = cmd["op"];
  auto named = tool_names_.find(name);
  if (named == tool_names_.end()) fail(sc.line, "the tool '" + name + "' was not saved with pen and PIP");
  const UserTool& tool = *session().find_tool(named->second);
  if (cmd.contains("color")) fail(sc.line, "a colour cannot be given with pen and PIP");
  if (cmd.contains("visible") && !cmd["visible"].get<bool>())
    fail(sc.line, "an invisible object cannot be made with pen and PIP");
  // The inputs in the tool's order; the session's tool names them by the session's ids.
  std::vector<std::string> selection;
  ordered_json expected = {{"op", tool.name}};
  interaction::MappingInput in;
  for (std::size_t i = 0; i < script_tool.inputs.size(); ++i) {
    selection.push_back(session_id(sc.line, cmd.at(script_tool.inputs[i].id).get<std::string>()));
    expected[tool.inputs[i].id] = selection.back();
    in.selection.push_back({selection.back(), session().find(selection.back())->evaluation.kind});
  }
  const interaction::MappingResult m = interaction::map_selection(*tool.op, in);
  if (!m.command) fail(sc.line, "the PIP cannot apply the tool to these inputs: " + m.error);
  if (*m.command != expected)
    fail(sc.line, "the PIP cannot apply the tool so: selecting its inputs in order gives " + m.command->dump() +
                      " instead of " + expected.dump());
  const CommandOutcome ref = reference_.apply(nlohmann::json(cmd));
  set_active_layer(user, cmd.value("layer", int64_t(0)));
  select(sc.line, user, selection);
  const std::size_t before = p_.result().command_records.size(), objects = session().size();
  press(user, "op:" + tool.name);
  const std::size_t k = tool.steps.size();
  if (issued_since(before) != 1 || session().size() != objects + k)
    fail(sc.line, "pressing 'op:" + tool.name + "' did not apply the tool: " + layer().view(user).status);
  // The application's objects, in the same order in both constructions.
  const auto mine = session().objects(), refs = reference_.objects();
  for (std::size_t i = 0; i < k; ++i)
    ids_[refs[refs.size() - k + i].definition.id] = mine[mine.size() - k + i].definition.id;
  check(sc.line, ref.id);
}

}  // namespace c3d::sim::synth::detail
