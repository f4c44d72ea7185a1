// `c3d ops`: the operations of the registry, one a line (name, title, menu,
// result kind, fields with their defaults); --markdown the PIP's menu tables
// of docs/interaction.md, made from the same registry.
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "c3d/core/interaction/menu_table.h"
#include "c3d/core/operation_registry.h"
#include "commands.h"

namespace c3d::tools {

namespace {

std::string default_text(const FieldValue& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    std::ostringstream s;
    s.precision(17);
    s << *d;
    return s.str();
  }
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&v)) return nlohmann::json(*s).dump();
  return "";
}

int run_ops(bool markdown) {
  const OperationRegistry& registry = OperationRegistry::builtin();
  if (markdown) {
    std::cout << interaction::menu_tables_markdown(interaction::PipLayout(registry));
    return 0;
  }
  for (const auto& op : registry.all()) {
    std::cout << op->name << "\t" << op->title << "\t" << menu_name(op->menu) << "\t" << kind_name(op->result) << "\t";
    for (std::size_t i = 0; i < op->fields.size(); ++i) {
      const FieldSpec& f = op->fields[i];
      std::cout << (i ? ", " : "") << f.name << (f.required ? "" : "?");
      if (const std::string d = default_text(f.default_value); !d.empty()) std::cout << " = " << d;
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Runner add_ops_command(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("ops", "List the operations of the construction language (the registry)");
  sub->add_flag("--markdown", *markdown, "print the PIP's menu tables of docs/interaction.md instead");
  return [markdown] { return run_ops(*markdown); };
}

}  // namespace c3d::tools
