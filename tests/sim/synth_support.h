#pragma once
// Shared helpers of the synthesis tests: a journal kept in memory, scripts
// from text, and the closed loop's other half - the session's samples fed
// through a fresh interaction layer.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/sim/synth/compare.h"
#include "c3d/sim/synth/synthesize.h"
#include "test_helpers.h"

namespace c3d::synth_test {

using namespace c3d::sim::synth;

using MemoryJournal = c3d::test::MemoryJournalWriter;  // test_helpers.h

inline Script script_of(const std::string& text, const std::string& name = "test") {
  std::istringstream in(text);
  return parse_script(in, name);
}

/// The script's own construction (what `c3d eval` gives).
inline std::unique_ptr<Construction> evaluate(const Script& s) {
  auto c = std::make_unique<Construction>();
  for (const auto& sc : s.commands) c->apply(nlohmann::json(sc.command));
  return c;
}

/// The samples of a session replayed through a fresh interaction layer.
struct LayerReplay {
  std::unique_ptr<Construction> construction = std::make_unique<Construction>();
  std::vector<journal::CommandRecord> commands;
};
inline LayerReplay replay_samples(const std::vector<journal::Record>& records,
                                  const interaction::InteractionOptions& options = {}) {
  LayerReplay r;
  interaction::InteractionLayer layer(*r.construction, options);
  for (const auto& rec : records)
    if (const auto* s = std::get_if<journal::Sample>(&rec)) {
      auto out = layer.feed(*s);
      for (auto& c : out.commands) r.commands.push_back(std::move(c));
    }
  return r;
}

inline std::vector<journal::CommandRecord> commands_of(const std::vector<journal::Record>& records) {
  std::vector<journal::CommandRecord> out;
  for (const auto& rec : records)
    if (const auto* c = std::get_if<journal::CommandRecord>(&rec)) out.push_back(*c);
  return out;
}

inline std::string command_text(const std::vector<journal::CommandRecord>& cs) {
  std::string s;
  for (const auto& c : cs)
    s += std::to_string(c.seq) + " " + std::to_string(c.user) + " " + nlohmann::json(c.t).dump() +
         " " + c.command.dump() + " " + c.hash.value_or("-") + "\n";
  return s;
}

/// Replaying a session's samples through a fresh layer gives its recorded
/// commands and the script's construction (ids renamed by `result`), at the
/// same undo position (the same number of steps to take back). Call it with
/// ASSERT_NO_FATAL_FAILURE.
inline void expect_samples_replay_to_the_script(const Script& script, const std::vector<journal::Record>& records,
                                                const SynthResult& result) {
  const LayerReplay replay = replay_samples(records);
  ASSERT_EQ(command_text(replay.commands), command_text(commands_of(records)));
  const auto expected = evaluate(script);
  const auto difference = compare_constructions(*expected, *replay.construction, result.ids);
  EXPECT_FALSE(difference) << *difference;
  EXPECT_EQ(replay.construction->undo_position(), expected->undo_position());
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh path under the test's temporary directory.
inline std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "c3d_synth_tests";
  std::filesystem::create_directories(dir);
  const auto p = dir / (std::to_string(::getpid()) + "_" + name);
  std::error_code ec;
  std::filesystem::remove(p, ec);
  return p.string();
}

/// Runs a command line; returns its exit code, stdout and stderr in `out`.
inline int run(const std::string& command, std::string* out = nullptr) {
  const std::string log = temp_path("run.log");
  const int rc = std::system((command + " > " + log + " 2>&1").c_str());
  if (out) *out = read_bytes(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline std::string sim_binary() {
  return (std::filesystem::path(C3D_BINARY).parent_path() / "c3d-sim").string();
}

}  // namespace c3d::synth_test
