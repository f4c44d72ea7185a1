#pragma once
// Where desktop mode's keys come from: the OpenCV window (a person at the
// keyboard, stamped with a real clock) or a key file (a script, its times
// from the file, so a scripted run journals the same bytes every time).
//
// The desktop loop draws frame i, then asks for the keys of its time span
// [i/fps, (i+1)/fps): poll((i + 1) / fps). The window waits a little for a
// key and ignores the span; a script hands over its keys with t before it.
//
// Key file (docs/ar.md): JSON Lines, one key event a line,
//   {"t": 0.5, "key": "right"}
//   {"t": 1.0, "key": "space", "down": true}
// t in seconds (finite, >= 0, at most kMaxKeyTime, never before the previous line's), key one of
// desktop_keys.h's names, down optional (default true; key-up only matters
// for space). Blank lines and lines starting with '#' are skipped. Any other
// field, a missing one or a wrong type is an error naming FILE:LINE.
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "c3d/ar_runtime/ar_session.h"
#include "c3d/ar_runtime/frame_source.h"
#include "c3d/core/interaction/desktop_rig.h"

namespace c3d::ar {

/// A key file is one session: a key after a day (seconds) is a mistake (a
/// time in milliseconds, say), refused with its line. (The desktop loop walks
/// every frame span up to the last key: a day at 30 fps is 2.6 million cheap
/// polls when nothing is drawn; t = 1e9 would have been 3e10.)
inline constexpr double kMaxKeyTime = 86400.0;

struct KeyPoll {
  std::vector<interaction::KeyEvent> keys;  // in time order
  bool quit = false;                        // no more keys: the loop draws one last frame and ends
};

class KeySource {
 public:
  virtual ~KeySource() = default;
  /// The keys up to `until` (session seconds: the end of the frame just drawn).
  virtual KeyPoll poll(double until) = 0;
};

/// Parses a key file's text; `name` is used in errors ("NAME:LINE: ...").
/// Throws ArError for a malformed line or a file without keys.
std::vector<interaction::KeyEvent> parse_key_script(std::istream& in, const std::string& name);
/// Reads and parses a key file (ArError naming it when it cannot be read).
std::vector<interaction::KeyEvent> read_key_file(const std::string& path);
/// Hands out `keys` (in time order) by their times; quit once all are out.
std::unique_ptr<KeySource> make_script_key_source(std::vector<interaction::KeyEvent> keys);

/// The keys of the OpenCV windows (the caller creates and shows them): each
/// poll waits up to `wait_ms` for a key (desktop_keys.h: space toggles
/// the pen's button, q or Esc quits) and stamps it with `clock`, counted from
/// the source's creation; the window's mouse button (`mouse.mouse`, kept up to
/// date by the caller's mouse callback) presses and releases the pen's button.
std::unique_ptr<KeySource> make_window_key_source(const ButtonInput& mouse, Clock clock = {}, int wait_ms = 30);

}  // namespace c3d::ar
