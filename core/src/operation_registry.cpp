#include "c3d/core/operation_registry.h"

#include "c3d/core/errors.h"
#include "c3d/core/user_tool.h"
#include "ops/register_ops.h"

namespace c3d {

std::string_view menu_name(Menu m) {
  switch (m) {
    case Menu::Points: return "Points";
    case Menu::TwoD: return "2D";
    case Menu::ThreeD: return "3D";
    case Menu::Construct: return "Construct";
    case Menu::Intersect: return "Intersect";
    case Menu::Transform: return "Transform";
    case Menu::Diffgeo: return "Diffgeo";
    case Menu::Measure: return "Measure";
    case Menu::Edit: return "Edit";
    case Menu::Tools: return "Tools";
  }
  return "?";
}

const FieldSpec* OperationSpec::field(std::string_view n) const {
  const int i = field_index(n);
  return i < 0 ? nullptr : &fields[i];
}

int OperationSpec::field_index(std::string_view n) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == n) return static_cast<int>(i);
  return -1;
}

namespace {

/// "curvature_circle" -> "curvature circle".
std::string title_of(const std::string& name) {
  std::string t = name;
  for (char& ch : t)
    if (ch == '_') ch = ' ';
  return t;
}

}  // namespace

void OperationRegistry::add(OperationSpec spec) {
  if (by_name_.count(spec.name)) throw Error("operation registered twice: " + spec.name);
  if (spec.title.empty()) spec.title = title_of(spec.name);
  ops_.push_back(std::make_unique<OperationSpec>(std::move(spec)));
  by_name_.emplace(ops_.back()->name, ops_.back().get());
}

const OperationSpec* OperationRegistry::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : it->second;
}

const OperationRegistry& OperationRegistry::builtin() {
  static const OperationRegistry registry = [] {
    OperationRegistry r;
    ops::register_all(r);
    return r;
  }();
  return registry;
}

}  // namespace c3d
