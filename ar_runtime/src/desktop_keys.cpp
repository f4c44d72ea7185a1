#include "c3d/ar_runtime/desktop_keys.h"

#include <array>
#include <utility>

namespace c3d::ar {

std::optional<std::string> desktop_key_name(int code) {
  // GTK (X11 keysyms) and Qt key codes of the special keys.
  static const std::array<std::pair<int, const char*>, 16> special{{
      {0xff51, "left"}, {0xff52, "up"}, {0xff53, "right"}, {0xff54, "down"},
      {0xff55, "page_up"}, {0xff56, "page_down"}, {0xff50, "home"}, {0xff57, "end"},
      {0x1000012, "left"}, {0x1000013, "up"}, {0x1000014, "right"}, {0x1000015, "down"},
      {0x1000016, "page_up"}, {0x1000017, "page_down"}, {0x1000010, "home"}, {0x1000011, "end"},
  }};
  for (const auto& [c, name] : special)
    if (c == code) return std::string(name);
  if (code == ' ') return std::string("space");
  int c = code & 0xffff;
  if (c >= 'A' && c <= 'Z') c = c - 'A' + 'a';
  switch (c) {
    case '0': case '1': case 'w': case 'e': case 'd': case 'g': case 't': case 'r': case 'f':
      return std::string(1, static_cast<char>(c));
    default:
      return std::nullopt;
  }
}

const std::vector<std::string>& desktop_key_names() {
  static const std::vector<std::string> names{"left", "right", "up", "down", "page_up", "page_down",
                                              "home", "end", "space", "0", "1", "w", "e", "d", "g", "t", "r", "f"};
  return names;
}

bool is_quit_key(int code) { return code == 27 || (code & 0xffff) == 'q'; }

}  // namespace c3d::ar
