// The synthesizer's top level: the people and their places, the session
// header, the script performed command by command, the final check.
#include "c3d/sim/synth/synthesize.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "c3d/core/bbox.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/state_hash.h"
#include "c3d/sim/synth/motion.h"
#include "synth/performer.h"
#include "synth/pointing.h"
#include "synth/student.h"

namespace c3d::sim::synth {

using detail::Body;
using nlohmann::ordered_json;

namespace {

void check_options(const SynthOptions& o) {
  auto bad = [](const std::string& what) { throw ScriptError(0, what); };
  if (!(o.rate >= 1 && o.rate <= 2000)) bad("the rate must be 1 to 2000 samples per second");
  if (!(o.users >= 1 && o.users <= 16)) bad("the number of users must be 1 to 16");
  if (!(o.tempo >= 0.2 && o.tempo <= 5)) bad("the tempo must be 0.2 to 5");
  if (!(o.viewing_distance >= 0.2 && o.viewing_distance <= 2)) bad("the viewing distance must be 0.2 to 2 m");
  const NoiseOptions& n = o.noise;
  if (!(n.position >= 0 && n.position <= 0.01)) bad("position noise must be 0 to 0.01 m");
  if (!(n.rotation >= 0 && n.rotation <= 5)) bad("rotation noise must be 0 to 5 degrees");
  if (!(n.latency >= 0 && n.latency <= 0.1)) bad("latency must be 0 to 0.1 s");
  if (!(n.drop >= 0 && n.drop < 0.5)) bad("the drop probability must be 0 to below 0.5");
  if (o.desktop && n.any()) bad("desktop mode has no tracker noise (keys are exact)");
}

int64_t user_of(const ScriptCommand& c, std::size_t position, const SynthOptions& o) {
  if (c.command.contains("user")) {
    const auto u = c.command["user"].get<int64_t>();
    if (u < 0 || u >= o.users)
      throw ScriptError(c.line, "user " + std::to_string(u) + " is not in the session (" +
                                    std::to_string(o.users) + " users: give --users)");
    return u;
  }
  return o.users > 1 ? static_cast<int64_t>(position % static_cast<std::size_t>(o.users)) : 0;
}

/// Everything the pen may have to reach, over the whole script.
BBox scene_bounds(const Script& script) {
  Construction c;
  BBox box;
  for (const auto& sc : script.commands) {
    const CommandOutcome done = c.apply(nlohmann::json(sc.command));
    if (const auto& to = sc.command.value("to", ordered_json()); to.is_array() && to.size() == 3)
      box.add(Vec3(to[0].get<double>(), to[1].get<double>(), to[2].get<double>()));
    for (const std::string& id : done.ids)
      if (auto o = c.find(id); o && o->evaluation.defined())
        for (const Vec3& p : detail::candidate_tips(*o->evaluation.value))
          if (p.allFinite() && p.cwiseAbs().maxCoeff() < 100) box.add(p);
  }
  if (box.is_empty()) {
    box.add(Vec3(-0.2, -0.2, 0));
    box.add(Vec3(0.2, 0.2, 0.3));
  }
  return box;
}

/// The users stand side by side on the scene's -y side (looking along +y),
/// `distance` in front of it, each holding the PIP in the left hand in front of
/// the chest (0.35 m in front of the eyes), clear of the scene at the default
/// distance. `box.min.y() - 0.4 + (0.75 - distance)` is exactly the former
/// `box.min.y() - 0.4` at the default, so default sessions keep their bytes.
std::vector<Body> place_users(const BBox& box, int users, double distance) {
  const Vec3 c = (box.min + box.max) / 2;
  std::vector<Body> bodies;
  for (int k = 0; k < users; ++k) {
    Body b;
    b.user = k;
    const double x = c.x() + (k - (users - 1) / 2.0) * 0.9;
    b.head = Vec3(x, box.min.y() - distance, c.z() + 0.4);
    b.hand = b.head + Vec3(0.22, 0.15, -0.35);
    const Vec3 pip(x - 0.28, box.min.y() - 0.4 + (0.75 - distance), b.head.z() - 0.4);
    b.pip = {pip, panel_facing(pip, b.head)};
    b.tip = b.hand + Vec3(0.0, 0.2, 0.05);
    b.gaze = b.tip;
    bodies.push_back(b);
  }
  return bodies;
}

ordered_json header_fields(const Script& script, const SynthOptions& o) {
  ordered_json users = ordered_json::array(), devices = ordered_json::array();
  for (int k = 0; k < o.users; ++k) {
    users.push_back(k);
    for (const char* d : {"hmd", "pip", "pen"}) devices.push_back(d + std::to_string(k));
  }
  std::string text;
  for (const auto& c : script.commands) text += c.command.dump() + "\n";
  const auto& io = o.interaction;
  ordered_json fields = {
      {"generator", "c3d-sim synth"},
      {"script", script.name},
      {"script_sha256", sha256_hex(text)},
      {"users", users},
      {"devices", devices},
      {"mode", o.desktop ? "desktop" : "tracked"},
      {"rate", o.desktop ? 20.0 : o.rate},
      {"seed", o.seed},
      {"tempo", o.tempo},
      {"noise",
       {{"position", o.noise.position},
        {"rotation", o.noise.rotation},
        {"latency", o.noise.latency},
        {"drop", o.noise.drop}}},
      {"interaction",
       {{"pick_radius", io.pick_radius},
        {"drag_threshold", io.drag_threshold},
        {"gaze_interval", io.gaze_interval},
        {"max_layer", io.max_layer},
        {"glue_to_unselected", io.glue_to_unselected},
        {"record_hashes", io.record_hashes},
        {"hash_drag_moves", io.hash_drag_moves},
        {"first_seq", io.first_seq}}},
  };
  // Only when changed, so that sessions at the default keep their bytes.
  if (!io.forbidden.empty()) fields["interaction"]["forbid"] = io.forbidden;
  if (io.self_check) fields["interaction"]["self_check"] = true;
  if (io.max_checks > 0) fields["interaction"]["max_checks"] = io.max_checks;
  if (o.viewing_distance != SynthOptions().viewing_distance) fields["viewing_distance"] = o.viewing_distance;
  if (o.header_extra.is_object())
    for (auto it = o.header_extra.begin(); it != o.header_extra.end(); ++it)
      if (!fields.contains(it.key())) fields[it.key()] = it.value();
  return fields;
}

/// The JSON Lines interchange file (session.md), one canonical line a record.
class JsonlWriter final : public journal::JournalWriter {
 public:
  explicit JsonlWriter(const std::string& path) : out_(path, std::ios::binary) {
    if (!out_) throw journal::JournalError("cannot create '" + path + "'");
  }
  void write_header(const journal::SessionHeader& h) override {
    out_ << journal::session_header_line(h) << '\n';
  }
  void append(const journal::Record& r) override { out_ << journal::session_record_line(r) << '\n'; }
  void append_checkpoint(const journal::Checkpoint&) override {}
  void flush() override {
    out_.flush();
    if (!out_) throw journal::JournalError("writing the session file failed");
  }

 private:
  std::ofstream out_;
};

}  // namespace

SynthResult synthesize(const Script& script, const SynthOptions& options,
                       journal::JournalWriter& out) {
  check_options(options);
  if (script.commands.empty()) throw ScriptError(0, "the script holds no command");
  journal::SessionHeader header;
  header.fields = header_fields(script, options);
  out.write_header(header);

  Construction construction;
  interaction::InteractionLayer layer(construction, options.interaction);
  detail::Performer performer(layer, options, out,
                              place_users(scene_bounds(script), options.users, options.viewing_distance));
  detail::Student student(performer, options);

  // Everyone's devices are seen first; then the script, a command at a time.
  performer.dwell(0, 0.3);
  const auto& cmds = script.commands;
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const ScriptCommand& sc = cmds[i];
    const int64_t user = user_of(sc, i, options);
    if (sc.command.value("op", "") == "move") {
      // Consecutive moves of one point with one drag token are one drag.
      std::vector<ScriptCommand> group{sc};
      const auto token = sc.command.value("drag", std::string());
      while (!token.empty() && i + 1 < cmds.size() && cmds[i + 1].command.value("op", "") == "move" &&
             cmds[i + 1].command.value("drag", std::string()) == token &&
             cmds[i + 1].command["id"] == sc.command["id"])
        group.push_back(cmds[++i]);
      student.drag(group, user);
    } else {
      student.perform(sc, user);
    }
    performer.dwell(user, performer.motion().uniform(0.2, 0.5));  // a moment to look
  }
  student.check_all(cmds.back().line);
  performer.finish();

  SynthResult r = performer.result();
  r.ids = student.ids();
  r.final_hash = state_hash(construction);
  r.notes = student.notes();
  r.exact = student.exact();
  return r;
}

SynthResult synthesize_to_file(const Script& script, const SynthOptions& options,
                               const std::string& path) {
  bool created = false;
  try {
    if (path.ends_with(".jsonl")) {
      if (std::filesystem::exists(path))
        throw journal::JournalError("'" + path + "' exists (a session is never overwritten)");
      JsonlWriter writer(path);
      created = true;
      SynthResult r = synthesize(script, options, writer);
      writer.close();
      return r;
    }
    journal::SqliteJournalWriter writer(path);
    created = true;
    SynthResult r = synthesize(script, options, writer);
    writer.close();
    return r;
  } catch (...) {
    if (created) {
      std::error_code ec;
      for (const char* suffix : {"", "-wal", "-shm", "-journal"})
        std::filesystem::remove(path + suffix, ec);
    }
    throw;
  }
}

}  // namespace c3d::sim::synth
