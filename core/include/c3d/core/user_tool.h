#pragma once
// User tools (macros): part of a construction saved under a name - its
// inputs, and the steps that build its outputs from them - and applied to
// other inputs like a built-in operation. A tool is stored as built-in steps
// only (a tool that uses a tool has that tool's steps copied in), so applying
// one is a plain sequence of construction commands. Language: docs/language.md
// "User tools".
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/kind.h"
#include "c3d/core/operation.h"

namespace c3d {

class OperationRegistry;

struct ToolInput {
  std::string id;                       // the input's name inside the tool's steps
  std::vector<std::string> kind_names;  // kinds it accepts, as construction.md names them
  KindSet kinds;
};

struct UserTool {
  std::string name;
  std::string help;
  std::vector<ToolInput> inputs;
  /// Commands of built-in operations in dependency order, each with an "id"
  /// local to the tool; references name inputs or earlier steps.
  std::vector<nlohmann::json> steps;
  std::vector<std::string> outputs;  // ids of steps
  /// The tool as an operation: one reference field per input, named by the
  /// input's id, in the Tools menu; its result is the first output's kind as
  /// its operation declares it. The parser, the PIP and the synthesizer read
  /// the tool's inputs from here. It has no builder: applying the tool
  /// expands its steps.
  std::shared_ptr<const OperationSpec> op;

  /// The tool as a self-contained define_tool command (its steps form).
  nlohmann::json to_command() const;
};

/// Finds a tool already defined, or null.
using ToolLookup = std::function<const UserTool*(const std::string& name)>;

/// The "name" of a define_tool command, checked: a valid id, no built-in
/// operation or command, no tool defined before. Throws CommandError.
std::string check_tool_name(const nlohmann::json& command, const OperationRegistry& registry,
                            const ToolLookup& known);

/// Reads a define_tool command in its steps form (docs/language.md): checks
/// the name (a valid id, no built-in operation or command, no tool defined
/// before), the inputs' kinds, that every step is a built-in operation or an
/// earlier tool (copied in) whose references name inputs or earlier steps, that
/// every output depends on an input and every input is used. Steps no output
/// needs are dropped. Throws CommandError naming the problem.
UserTool parse_user_tool(const nlohmann::json& command, const OperationRegistry& registry,
                         const ToolLookup& known);

/// "P (a point), Q (a point)" for messages and help.
std::string inputs_text(const UserTool& tool);

/// The id that step `step` of an application `app_id` of `tool` gets in the
/// construction: the application's id for a tool's only output, else
/// app_id + "_" + step.
std::string applied_step_id(const UserTool& tool, const std::string& app_id,
                            const std::string& step);

/// The construction commands that apply `tool` to `inputs` (ids, in the
/// order of tool.inputs) as application `app_id`: every step with its ids
/// derived by applied_step_id and its references renamed; steps that are not
/// outputs are hidden ("visible": false); `attributes` (user, layer, color,
/// visible) go onto every step, visible onto the outputs only.
std::vector<nlohmann::json> expand_user_tool(const UserTool& tool, const OperationRegistry& registry,
                                             const std::string& app_id,
                                             const std::vector<std::string>& inputs,
                                             const nlohmann::json& attributes);

}  // namespace c3d
