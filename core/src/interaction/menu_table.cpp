#include "c3d/core/interaction/menu_table.h"

#include "c3d/core/interaction/input_mapping.h"

namespace c3d::interaction {

std::string menu_tables_markdown(const PipLayout& layout) {
  std::string out;
  for (Menu m : layout.bar()) {
    out += "### " + std::string(menu_name(m)) + "\n\n| button | select (in this order within a kind) | result |\n|---|---|---|\n";
    for (const OpButton& b : layout.buttons(m))
      out += "| " + b.label + " | " + describe_inputs(*b.op, b.choice, b.alternative) + " | " +
             std::string(kind_name(b.op->result)) + ": " + b.op->help + " |\n";
    out += "\n";
  }
  return out;
}

}  // namespace c3d::interaction
