#include "user_tool_capture.h"

#include <map>
#include <set>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"

namespace c3d {

using nlohmann::json;

namespace {

json field_json(const Construction& c, const FieldValue& f) {
  return std::visit(
      [&](const auto& x) -> json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return nullptr;
        else if constexpr (std::is_same_v<T, Ref>) return c.id_of_slot(x.slot);
        else if constexpr (std::is_same_v<T, std::vector<Ref>>) {
          json a = json::array();
          for (Ref r : x) a.push_back(c.id_of_slot(r.slot));
          return a;
        } else if constexpr (std::is_same_v<T, std::vector<std::vector<Ref>>>) {
          json a = json::array();
          for (const auto& row : x) {
            json r = json::array();
            for (Ref e : row) r.push_back(c.id_of_slot(e.slot));
            a.push_back(std::move(r));
          }
          return a;
        } else if constexpr (std::is_same_v<T, Name>) return x.text;
        else if constexpr (std::is_same_v<T, Vec3>) return json::array({x.x(), x.y(), x.z()});
        else if constexpr (std::is_same_v<T, Vec2>) return json::array({x.x(), x.y()});
        else return json(x);  // double, integer, bool, text, number grid
      },
      f);
}

std::vector<std::string> ids_of(const json& command, const char* key) {
  auto it = command.find(key);
  if (it == command.end()) throw CommandError(std::string("define_tool: missing field '") + key + "'");
  if (!it->is_array() || it->empty())
    throw CommandError(std::string("define_tool: field '") + key + "': expected a non-empty list of object ids");
  std::vector<std::string> out;
  for (const auto& e : *it) {
    if (!e.is_string()) throw CommandError(std::string("define_tool: field '") + key + "': expected object ids");
    out.push_back(e.get<std::string>());
  }
  return out;
}

}  // namespace

json command_of(const Construction& c, const ObjectView& v) {
  json out = {{"op", v.definition.op->name}, {"id", v.definition.id}};
  for (std::size_t i = 0; i < v.definition.fields.size(); ++i)
    if (!std::holds_alternative<std::monostate>(v.definition.fields[i]))
      out[v.definition.op->fields[i].name] = field_json(c, v.definition.fields[i]);
  return out;
}

json capture_user_tool(const Construction& c, const json& command) {
  const std::vector<std::string> inputs = ids_of(command, "inputs"), outputs = ids_of(command, "outputs");
  const std::string name = command.contains("name") && command["name"].is_string()
                               ? command["name"].get<std::string>() : std::string("?");
  const std::string where = "tool '" + name + "'";
  std::map<int, ObjectView> by_slot;
  for (const auto& v : c.objects()) by_slot.emplace(v.slot, v);
  json in_json = json::array();
  std::set<int> input_slots;
  for (const auto& id : inputs) {
    const auto v = c.find(id);
    if (!v) throw CommandError(where + ": no object has the id '" + id + "' (an input)");
    if (!input_slots.insert(v->slot).second) throw CommandError(where + ": the input '" + id + "' is listed twice");
    in_json.push_back({{"id", id}, {"kind", std::string(kind_name(v->evaluation.kind))}});
  }
  // Walk back from the outputs to the inputs; what is reached is a step.
  std::set<int> steps;
  for (const auto& id : outputs) {
    const auto v = c.find(id);
    if (!v) throw CommandError(where + ": no object has the id '" + id + "' (an output)");
    if (input_slots.count(v->slot))
      throw CommandError(where + ": the output '" + id + "' is an input; a tool's outputs are made by its steps");
    std::vector<int> work{v->slot};
    while (!work.empty()) {
      const int s = work.back();
      work.pop_back();
      if (input_slots.count(s) || !steps.insert(s).second) continue;
      const ObjectView& o = by_slot.at(s);
      if (o.definition.inputs.empty())
        throw CommandError(where + ": the output '" + id + "' depends on '" + o.definition.id +
                           "', which is not an input and not made from the inputs; select it as an input too");
      for (int in : o.definition.inputs) work.push_back(in);
    }
  }
  json steps_json = json::array();
  for (int s : steps) steps_json.push_back(command_of(c, by_slot.at(s)));  // ascending = creation order
  json out = {{"op", "define_tool"}, {"name", command.contains("name") ? command["name"] : json()}};
  if (command.contains("help")) out["help"] = command["help"];
  out["inputs"] = std::move(in_json);
  out["steps"] = std::move(steps_json);
  out["outputs"] = outputs;
  return out;
}

}  // namespace c3d
