#pragma once
// Synthetic sessions: a person performing a construction script with pen, PIP
// and HMD (or, in desktop mode, with the keyboard), written as a journal of
// samples plus the commands and UI events the interaction layer derives from
// them (docs/synth.md).
//
// The script is a scene of construction.md (JSON Lines, the format of
// `c3d eval`). Every command is performed as a student would: free points are
// clicked in point mode, glued points clicked near their selected object,
// inputs selected by pointing in the order of the command's reference fields,
// menus scrolled and opened and buttons pressed, sliders set for helical
// parameters and angles, `move` dragged, `set`/`delete`/`undo`/`redo` done
// with sliders and system buttons. The generator drives a live
// InteractionLayer while it writes the samples, so the commands it records are
// exactly the ones replaying the samples gives; it checks after each script
// command that the construction holds what the script asked for and throws
// ScriptError (naming the line) otherwise, or when a command cannot be done
// with pen and PIP at all (a sphere by a typed radius, a colour).
//
// Deterministic: the same script and options give the same bytes (no clock,
// seeded noise with its own generator and distributions).
#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/interaction/interaction_layer.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/scene_reader.h"

namespace c3d::sim::synth {

/// A script that cannot be read, evaluated or performed; line() is its line
/// (1-based; 0 for a problem of the whole script).
class ScriptError : public LineError {
 public:
  using LineError::LineError;
};

/// One command of a script with its line number.
struct ScriptCommand {
  std::size_t line = 0;
  nlohmann::ordered_json command;
};

struct Script {
  std::string name;  // recorded in the session header (a file's base name)
  std::vector<ScriptCommand> commands;
};

/// Reads a script (blank and '#' lines skipped). Throws ScriptError for a
/// malformed line or a command the kernel rejects (the script is evaluated).
Script parse_script(std::istream& in, const std::string& name = "script");
Script read_script_file(const std::string& path);

/// Tracker imperfections, all off by default (then clicks land exactly where
/// the script says and the replayed construction equals the script's).
struct NoiseOptions {
  double position = 0;  // standard deviation of position jitter per sample (metres)
  double rotation = 0;  // standard deviation of rotation jitter per sample (degrees)
  double latency = 0;   // tracker latency (seconds): a sample shows the pose of t - latency
  double drop = 0;      // probability that a sample is lost (0 <= drop < 0.5)
  bool any() const { return position > 0 || rotation > 0 || latency > 0 || drop > 0; }
};

struct SynthOptions {
  double rate = 120;   // samples per second of each device (Hz)
  uint64_t seed = 1;   // seeds the noise and the small variations of human motion
  NoiseOptions noise;
  /// Users present (each with pen<N>, pip<N>, hmd<N>). A command with a
  /// "user" field is performed by that user; commands without one are
  /// performed by user 0, or, with users > 1, round-robin by their position in
  /// the script (so their objects carry that user).
  int users = 1;
  /// Desktop mode (seed 5.5.2): the keyboard drives a virtual pen and PIP
  /// (InteractionLayer::feed_key); positions are then on its 1 cm grid and
  /// slider values on the nearest reachable steps.
  bool desktop = false;
  /// Slower (> 1) or faster (< 1) movements than a typical student.
  double tempo = 1.0;
  /// How far the eyes are in front of the scene's box (metres, horizontally,
  /// 0.2 to 2); the pen hand and the PIP keep their places relative to the
  /// eyes. At the default the head is 0.6-0.9 m from what it looks at; an
  /// HMD camera filming at about half a metre wants 0.3.
  double viewing_distance = 0.75;
  /// The interaction layer's options (also used when the session is replayed).
  interaction::InteractionOptions interaction;
  /// More header fields (session.md's optional "student" and "exercise",
  /// ...), written after the synthesizer's own; keys it writes itself win.
  nlohmann::ordered_json header_extra = nlohmann::ordered_json::object();
};

/// What a synthesis produced.
struct SynthResult {
  std::size_t samples = 0, commands = 0, events = 0;
  double duration = 0;  // session seconds
  /// Ids of the script's objects -> ids of the session's objects (the layer
  /// names new objects obj1, obj2, ...).
  std::map<std::string, std::string> ids;
  std::string final_hash;  // state hash of the session's construction at the end
  /// The commands the layer issued, in order (as journaled).
  std::vector<journal::CommandRecord> command_records;
  /// Whether the session's construction equals the script's exactly (no
  /// noise, no desktop grid, nothing approximated); checked at every command.
  bool exact = false;
  /// Where the performance had to differ from the script's commands ("line 4:
  /// the glued point is clicked at the point itself ...").
  std::vector<std::string> notes;
};

/// Performs the script and writes the session (header, then records in time
/// order) to `out`; out.close() is left to the caller. Throws ScriptError for
/// a script that cannot be performed, journal::JournalError from the writer.
SynthResult synthesize(const Script& script, const SynthOptions& options,
                       journal::JournalWriter& out);

/// The same into a new SQLite journal at `path` (refused if it exists), or,
/// for a path ending in ".jsonl", the JSON Lines interchange file; closed at
/// the end; a failed synthesis removes its partial file.
SynthResult synthesize_to_file(const Script& script, const SynthOptions& options,
                               const std::string& path);

}  // namespace c3d::sim::synth
