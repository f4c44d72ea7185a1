#include "c3d/ar_runtime/desktop_keys.h"

#include "c3d/core/interaction/desktop_rig.h"

#include <array>
#include <utility>

namespace c3d::ar {
namespace {

// Qt's special keys are 0x01000000 + n (left: 0x01000012), with no modifier
// bits. GTK's codes are the X keysym with the modifier state shifted into the
// upper half (keysym | state << 16): Shift 0x1, Caps Lock 0x2, Num Lock 0x10,
// a held mouse button 0x100..., so an arrow with Num Lock on is 0x10ff51.
// The one overlap, GTK's state "left mouse button held" alone (0x100 << 16),
// is read as Qt: that is this project's OpenCV, and Qt's F1 (0x01000030)
// must not be the key '0'.
constexpr int kQtSpecial = 0x01000000;
constexpr int kQtEscape = 0x01000000;

bool is_qt_special(int code) { return (code & ~0xffff) == kQtSpecial; }

/// The keysym of a GTK code (or the character of a plain one).
int keysym_of(int code) { return code & 0xffff; }

}  // namespace

std::optional<std::string> desktop_key_name(int code) {
  if (code < 0) return std::nullopt;  // no key within the wait
  static const std::array<std::pair<int, const char*>, 8> qt{{
      {0x1000012, "left"}, {0x1000013, "up"}, {0x1000014, "right"}, {0x1000015, "down"},
      {0x1000016, "page_up"}, {0x1000017, "page_down"}, {0x1000010, "home"}, {0x1000011, "end"},
  }};
  for (const auto& [c, name] : qt)
    if (c == code) return std::string(name);
  if (is_qt_special(code)) return std::nullopt;
  static const std::array<std::pair<int, const char*>, 8> gtk{{
      {0xff51, "left"}, {0xff52, "up"}, {0xff53, "right"}, {0xff54, "down"},
      {0xff55, "page_up"}, {0xff56, "page_down"}, {0xff50, "home"}, {0xff57, "end"},
  }};
  int c = keysym_of(code);
  for (const auto& [k, name] : gtk)
    if (k == c) return std::string(name);
  if (c == ' ') return std::string("space");
  if (c >= 'A' && c <= 'Z') c = c - 'A' + 'a';
  switch (c) {
    case '0': case '1': case 'w': case 'e': case 'd': case 'g': case 't': case 'r': case 'f':
      return std::string(1, static_cast<char>(c));
    default:
      return std::nullopt;
  }
}

const std::vector<std::string>& desktop_key_names() { return interaction::DesktopRig::key_names(); }

bool is_quit_key(int code) {
  if (code < 0) return false;
  if (code == kQtEscape) return true;
  if (is_qt_special(code)) return false;
  const int c = keysym_of(code);
  return c == 27 || c == 'q' || c == 'Q';
}

}  // namespace c3d::ar
