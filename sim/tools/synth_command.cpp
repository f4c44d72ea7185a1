// `c3d-sim synth SCRIPT.jsonl -o SESSION.sqlite`: a synthetic session in which
// a person performs the script with pen, PIP and HMD (docs/synth.md).
// Exit codes: 0 done, 1 the script cannot be read or performed or the journal
// cannot be written, 2 usage.
#include <filesystem>
#include <iostream>
#include <memory>

#include "c3d/core/journal/journal_store.h"
#include "c3d/sim/synth/synthesize.h"
#include "sim_commands.h"

namespace c3d::sim::tools {

namespace {

struct SynthCommandOptions {
  std::string script, output;
  synth::SynthOptions synth;
  bool noise = false;
  bool quiet = false;
  std::string student, exercise;
};

int run_synth(const SynthCommandOptions& o) {
  synth::SynthOptions opt = o.synth;
  if (!o.student.empty()) opt.header_extra["student"] = o.student;
  if (!o.exercise.empty()) opt.header_extra["exercise"] = o.exercise;
  if (o.noise) {  // a typical optical tracker, unless given one by one
    if (opt.noise.position == 0) opt.noise.position = 0.0005;
    if (opt.noise.rotation == 0) opt.noise.rotation = 0.2;
    if (opt.noise.latency == 0) opt.noise.latency = 0.015;
    if (opt.noise.drop == 0) opt.noise.drop = 0.01;
  }
  synth::Script script;
  try {
    script = synth::read_script_file(o.script);
  } catch (const synth::ScriptError& e) {
    std::cerr << o.script << (e.line() ? ":" + std::to_string(e.line()) : std::string()) << ": "
              << e.what() << "\n";
    return 1;
  }
  if (std::filesystem::exists(o.output)) {
    std::cerr << "c3d-sim synth: " << o.output << " exists (a journal is never overwritten)\n";
    return 1;
  }
  try {
    const synth::SynthResult r = synth::synthesize_to_file(script, opt, o.output);
    if (!o.quiet) {
      std::cout << o.output << ": " << r.duration << " s, " << r.samples << " samples, "
                << r.commands << " commands, " << r.events << " events; "
                << (r.exact ? "exactly the script's construction" : "the script's construction "
                                                                    "within the noise")
                << "\n";
      for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
    }
    return 0;
  } catch (const synth::ScriptError& e) {
    std::cerr << o.script << (e.line() ? ":" + std::to_string(e.line()) : std::string()) << ": "
              << e.what() << "\n";
  } catch (const Error& e) {
    std::cerr << "c3d-sim synth: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace

Runner add_synth_command(CLI::App& app) {
  auto opt = std::make_shared<SynthCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "synth", "Synthesize a session in which a person performs a construction script");
  cmd->add_option("script", opt->script, "Construction script (JSON Lines, as for c3d eval)")
      ->required();
  cmd->add_option("-o,--output", opt->output,
                  "The session to write (new): a .sqlite journal, or .jsonl (interchange)")
      ->required();
  cmd->add_option("--student", opt->student, "The header's \"student\" field");
  cmd->add_option("--exercise", opt->exercise, "The header's \"exercise\" field");
  auto& s = opt->synth;
  cmd->add_option("--rate", s.rate, "Samples per second of each device (default 120)")
      ->check(CLI::Range(1.0, 2000.0));
  cmd->add_option("--seed", s.seed, "Seed of the noise and of the motion's variations (default 1)");
  cmd->add_flag("--noise", opt->noise,
                "Typical tracker noise: 0.5 mm, 0.2 degrees, 15 ms latency, 1% dropped samples");
  cmd->add_option("--noise-position", s.noise.position, "Position jitter, standard deviation (m)")
      ->check(CLI::Range(0.0, 0.01));
  cmd->add_option("--noise-rotation", s.noise.rotation, "Rotation jitter, standard deviation (degrees)")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--noise-latency", s.noise.latency, "Tracker latency (s)")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("--noise-drop", s.noise.drop, "Probability that a sample is lost")
      ->check(CLI::Range(0.0, 0.49));
  cmd->add_option("--users", s.users,
                  "Users present; commands without \"user\" are shared round-robin (default 1)")
      ->check(CLI::Range(1, 16));
  cmd->add_flag("--desktop", s.desktop, "Desktop mode: the keyboard drives a virtual pen and PIP");
  cmd->add_option("--tempo", s.tempo, "Slower (> 1) or faster (< 1) movements (default 1)")
      ->check(CLI::Range(0.2, 5.0));
  cmd->add_option("--viewing-distance", s.viewing_distance,
                  "How far the eyes are in front of the scene (m, default 0.75)")
      ->check(CLI::Range(0.2, 2.0));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  return [opt] {
    if (opt->synth.desktop && (opt->noise || opt->synth.noise.any())) {
      std::cerr << "c3d-sim synth: --desktop has no tracker noise (keys are exact)\n";
      return 2;
    }
    return run_synth(*opt);
  };
}

}  // namespace c3d::sim::tools
