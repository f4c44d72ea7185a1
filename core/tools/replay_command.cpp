// `c3d replay SESSION`: replays a session's commands (a .sqlite journal or a
// .jsonl file) and prints the final construction like `c3d eval`; --verify
// compares every recorded state hash and names the first record that differs.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "c3d/core/construction.h"
#include "c3d/core/interaction/sample_replay.h"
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

void print_result(const ReplayCommandOptions& opt, const Construction& c) {
  if (opt.hash) std::cout << state_hash(c) << "\n";
  else std::cout << construction_to_text(c);
}

/// A session without command records: the layer derives them from the samples.
int run_samples_only(const ReplayCommandOptions& opt, const journal::JournalReader& reader,
                     const interaction::InteractionOptions& recorded) {
  const std::string& name = opt.session;
  interaction::SampleReplayOptions options;
  options.interaction = recorded;
  options.interaction.record_hashes = false;  // nothing recorded to compare them with
  options.until_t = opt.until_t;
  options.until_seq = opt.until_seq;
  Construction c;
  interaction::SampleReplayResult result;
  try {
    result = interaction::replay_samples(reader, c, options);
  } catch (const Error& e) {
    report(name, e.what());
    return 1;
  }
  for (const auto& w : result.warnings) std::cerr << name << ": warning: " << w << "\n";
  std::cerr << name << ": note: a session of tracker samples only: " << result.derived << " command"
            << (result.derived == 1 ? "" : "s") << " derived from " << result.samples
            << " samples by the interaction layer\n";
  if (opt.until_seq && result.last_seq < *opt.until_seq) {
    std::cerr << name << ": the samples give no command with seq " << *opt.until_seq << " (the last is "
              << result.last_seq << ")\n";
    return 1;
  }
  print_result(opt, c);
  return 0;
}

/// --verify of a recording whose samples drove its commands: the samples,
/// replayed through a fresh layer, must give the recorded commands and hashes.
int verify_derived(const ReplayCommandOptions& opt, const journal::JournalReader& reader,
                   const interaction::InteractionOptions& recorded) {
  const std::string& name = opt.session;
  if (!interaction::samples_drive_commands(reader, recorded)) {
    std::cerr << name << ": note: the samples do not drive the commands (typed or scripted commands "
                 "beside free samples): the state hashes were verified, the samples were not replayed\n";
    return 0;
  }
  interaction::SampleReplayOptions options;
  options.interaction = recorded;
  options.compare = true;
  Construction scratch;
  interaction::SampleReplayResult result;
  try {
    result = interaction::replay_samples(reader, scratch, options);
  } catch (const Error& e) {
    report(name, e.what());
    return 1;
  }
  if (result.divergence) {
    std::cerr << name << ": " << result.divergence->describe() << "\n";
    return 1;
  }
  return 0;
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
  interaction::InteractionOptions recorded;
  std::size_t commands = 0, samples = 0;
  try {
    recorded = interaction::recorded_interaction_options(reader->header());
    reader->for_each(0, [&](std::size_t, const journal::Record& r) {
      commands += std::holds_alternative<journal::CommandRecord>(r);
      samples += std::holds_alternative<journal::Sample>(r);
      return true;
    });
  } catch (const Error& e) {
    report(name, e.what());
    return 1;
  }
  if (commands == 0 && samples > 0) return run_samples_only(opt, *reader, recorded);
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
  if (opt.verify && samples > 0 && !opt.until_t && !opt.until_seq)
    if (int code = verify_derived(opt, *reader, recorded)) return code;
  print_result(opt, c);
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
