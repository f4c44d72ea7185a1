#include "c3d/core/interaction/menu_table.h"

#include "c3d/core/interaction/input_mapping.h"

namespace c3d::interaction {

std::string menu_tables_markdown(const PipLayout& layout) {
  std::string out;
  for (Menu m : layout.bar()) {
    out += "### " + std::string(menu_name(m)) + "\n\n| button | select (in this order within a kind) | result |\n|---|---|---|\n";
    if (m == Menu::Tools)  // the user's tools come and go; the define buttons stay
      out += "| tool inputs | the objects that become the inputs of a new tool | (none): remembers them as the new "
             "tool's inputs |\n| save tool | the new tool's outputs | (none): saves them, with what they are made of "
             "back to the inputs, as the next tool1, tool2, ... (`define_tool`) |\n";
    for (const OpButton& b : layout.buttons(m))
      out += "| " + b.label + " | " + describe_inputs(*b.op, b.choice, b.alternative) + " | " +
             std::string(kind_name(b.op->result)) + ": " + b.op->help + " |\n";
    out += "\n";
  }
  return out;
}

}  // namespace c3d::interaction
