#include "c3d/core/journal/record_validation.h"

#include <cmath>
#include <string>

namespace c3d::journal {

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

[[noreturn]] void fail(std::string_view where, const std::string& what) {
  throw JournalError(where.empty() ? what : std::string(where) + ": " + what);
}

std::string shown(std::string_view s) {
  // Untrusted text in a message: bounded and without control characters.
  std::string out = "\"";
  for (char c : s.substr(0, 40)) out.push_back(static_cast<unsigned char>(c) < 0x20 ? '?' : c);
  if (s.size() > 40) out += "...";
  return out + "\"";
}

void check_time(double t, std::string_view where) {
  if (!std::isfinite(t)) fail(where, "the time t is not a finite number");
}

}  // namespace

bool is_valid_device_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxDeviceNameBytes || !is_letter(name[0])) return false;
  for (char c : name)
    if (!is_letter(c) && !is_digit(c) && c != '_') return false;
  return true;
}

bool is_valid_event_key(std::string_view key) {
  if (key.empty() || key.size() > kMaxEventKeyBytes || !(is_letter(key[0]) || key[0] == '_'))
    return false;
  for (char c : key)
    if (!is_letter(c) && !is_digit(c) && c != '_' && c != '.' && c != '-') return false;
  for (const char* reserved :
       {"t", "sample", "command", "seq", "hash", "user", "checkpoint", "format", "version"})
    if (key == reserved) return false;
  return true;
}

bool is_valid_hash(std::string_view hash) {
  if (hash.empty() || hash.size() > kMaxHashBytes) return false;
  for (char c : hash)
    if (!is_letter(c) && !is_digit(c) && std::string_view("_:+/=-").find(c) == std::string_view::npos)
      return false;
  return true;
}

void validate_sample(const Sample& s, std::string_view where) {
  check_time(s.t, where);
  if (!is_valid_device_name(s.device))
    fail(where, "the device name " + shown(s.device) +
                    " is not a name (a letter, then letters, digits or '_', at most 64)");
  if (!s.pos.allFinite()) fail(where, "the position of " + s.device + " is not finite");
  double n2 = 0;
  for (double q : s.rot) {
    if (!std::isfinite(q)) fail(where, "the rotation of " + s.device + " is not finite");
    n2 += q * q;
  }
  if (std::abs(std::sqrt(n2) - 1.0) > kQuaternionNormTolerance)
    fail(where, "the rotation of " + s.device + " is not a unit quaternion (norm " +
                    std::to_string(std::sqrt(n2)) + ")");
  if (s.buttons < 0) fail(where, "the button mask of " + s.device + " is negative");
}

void validate_command(const CommandRecord& c, std::string_view where) {
  check_time(c.t, where);
  if (!c.command.is_object()) fail(where, "the command is not a JSON object");
  if (c.seq < 0) fail(where, "the command's seq is negative");
  if (c.user < 0 || c.user > kMaxUser) fail(where, "the command's user is out of range");
  if (c.hash && !is_valid_hash(*c.hash))
    fail(where, "the command's hash " + shown(*c.hash) + " is not a hash");
}

void validate_event(const EventRecord& e, std::string_view where) {
  check_time(e.t, where);
  if (!is_valid_event_key(e.key))
    fail(where, "the record key " + shown(e.key) +
                    " is not a key (a letter or '_', then letters, digits, '_', '.', '-'; at "
                    "most 64; not a reserved key)");
}

void validate_checkpoint(const Checkpoint& c, std::string_view where) {
  if (c.seq < 1) fail(where, "the checkpoint's seq is not positive");
  if (!is_valid_hash(c.hash)) fail(where, "the checkpoint's hash " + shown(c.hash) + " is not a hash");
  if (c.state.size() > kMaxCheckpointBytes)
    fail(where, "the checkpoint's state is too large (" + std::to_string(c.state.size()) + " bytes)");
}

void validate_record(const Record& r, std::string_view where) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Sample>) validate_sample(x, where);
        else if constexpr (std::is_same_v<T, CommandRecord>) validate_command(x, where);
        else validate_event(x, where);
      },
      r);
}

}  // namespace c3d::journal
