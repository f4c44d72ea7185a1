// `c3d replay SESSION`: replays a session's commands (a .sqlite journal or a
// .jsonl file) and prints the final construction like `c3d eval`; --verify
// compares every recorded state hash and names the first record that differs.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/scene_writer.h"
#include "c3d/core/state_hash.h"
#include "commands.h"

namespace c3d::tools {

namespace {

struct ReplayCommandOptions {
  std::string session;
  bool verify = false;
  bool hash = false;
  std::optional<double> until_t;
  std::optional<int64_t> until_seq;
};

/// "PATH: message", unless the message names the path already.
void report(const std::string& path, const std::string& message) {
  if (message.rfind(path + ": ", 0) == 0) std::cerr << message << "\n";
  else std::cerr << path << ": " << message << "\n";
}

int run_replay(const ReplayCommandOptions& opt) {
  const std::string& name = opt.session;
  if (opt.until_t && !std::isfinite(*opt.until_t)) {
    std::cerr << "c3d replay: --until needs a finite time in seconds\n";
    return 2;
  }
  std::unique_ptr<journal::JournalReader> reader;
  try {
    reader = journal::open_journal_reader(name);  // by content: SQLite or JSON Lines
  } catch (const Error& e) {
    report(name, e.what());
    return 1;
  }
  journal::ReplayOptions options;
  options.verify = opt.verify;
  options.until_t = opt.until_t;
  options.until_seq = opt.until_seq;
  options.seek = !opt.verify;  // verifying means every command, from the start
  Construction c;
  journal::ReplayResult result;
  try {
    journal::Replayer replayer(*reader, c, options);
    result = replayer.advance();
  } catch (const Error& e) {  // the journal failed while being read
    report(name, e.what());
    return 1;
  }
  if (result.divergence) {
    std::cerr << name << ": " << result.divergence->describe() << "\n";
    return 1;
  }
  if (!result.checkpoint_error.empty())
    std::cerr << name << ": note: a checkpoint was not used (" << result.checkpoint_error
              << "); replayed from the start\n";
  if (opt.until_seq && result.status == journal::ReplayResult::Status::Finished &&
      result.last_seq < *opt.until_seq) {
    std::cerr << name << ": there is no command with seq " << *opt.until_seq << " (the last is "
              << result.last_seq << ")\n";
    return 1;
  }
  if (opt.hash) std::cout << state_hash(c) << "\n";
  else std::cout << construction_to_text(c);
  return 0;
}

}  // namespace

Runner add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Replay a session (.sqlite journal or .jsonl) and print its final construction");
  sub->add_option("session", opt->session, "session file (.sqlite or .jsonl)")->required();
  sub->add_flag("--verify", opt->verify,
                "compare the state hash after every command with the recorded one; exit 1 "
                "naming the first record that differs");
  sub->add_option("--until", opt->until_t, "stop after the last record at or before T (seconds)");
  sub->add_option("--until-seq", opt->until_seq, "stop right after command N")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--hash", opt->hash, "print only the final state hash (SHA-256)");
  return [opt] { return run_replay(*opt); };
}

}  // namespace c3d::tools
