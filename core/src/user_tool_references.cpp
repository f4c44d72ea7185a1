#include "user_tool_references.h"

#include <algorithm>

namespace c3d {

void for_each_reference(const OperationSpec& op, nlohmann::json& command,
                        const std::function<void(nlohmann::json& ref, const FieldSpec& field)>& visit) {
  auto one = [&](nlohmann::json& j, const FieldSpec& f) {
    if (j.is_string()) visit(j, f);
  };
  for (const FieldSpec& f : op.fields) {
    auto it = command.find(f.name);
    if (it == command.end()) continue;
    nlohmann::json& v = *it;
    switch (f.type) {
      case FieldType::Ref: one(v, f); break;
      case FieldType::RefOrName:
        if (v.is_string() && std::find(f.choices.begin(), f.choices.end(), v.get<std::string>()) == f.choices.end())
          visit(v, f);
        break;
      case FieldType::RefList:
        if (v.is_array())
          for (auto& e : v) one(e, f);
        break;
      case FieldType::RefGrid:
        if (v.is_array())
          for (auto& row : v)
            if (row.is_array())
              for (auto& e : row) one(e, f);
        break;
      default: break;
    }
  }
}

}  // namespace c3d
