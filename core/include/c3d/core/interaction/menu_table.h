#pragma once
// The table of the PIP's menus that docs/interaction.md shows ("The menus and
// what to select"), made from the registry through the PIP's layout: per menu
// of the bar, one row per button with its label, what to select (the help
// note's text) and the result's kind and help. `c3d ops --markdown` prints
// it; a test compares it with the document, so the two cannot drift.
#include <string>

#include "c3d/core/interaction/pip_layout.h"

namespace c3d::interaction {

std::string menu_tables_markdown(const PipLayout& layout);

}  // namespace c3d::interaction
