// Fuzz target: the JSON Lines session reader on arbitrary bytes. It must
// refuse with a JournalError or read; what it read, written in c3d's form,
// must read back to the same lines (so export -> import -> export is stable).
// Any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "c3d/core/journal/session_jsonl.h"

namespace {

using namespace c3d::journal;

/// The file in c3d's canonical form.
std::string canonical(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  double last_command_t = 0;
  read_session_jsonl(in, {[&](const SessionHeader& h) { out += session_header_line(h) + "\n"; },
                          [&](std::size_t, std::size_t, const Record& r) {
                            if (const auto* c = std::get_if<CommandRecord>(&r)) last_command_t = c->t;
                            out += session_record_line(r) + "\n";
                          },
                          [&](std::size_t, const Checkpoint& c) {
                            out += session_checkpoint_line(last_command_t, c) + "\n";
                          }});
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  std::string first;
  try {
    first = canonical(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const JournalError&) {
    return 0;  // refused: fine
  }
  // Accepted input: its canonical form must be accepted and be a fixed point.
  if (canonical(first) != first) std::abort();
  return 0;
}
