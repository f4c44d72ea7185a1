#include "c3d/core/interaction/sample_replay.h"

#include <deque>
#include <sstream>

#include "c3d/core/errors.h"

namespace c3d::interaction {

using nlohmann::ordered_json;

namespace {

const ordered_json* member(const ordered_json& o, const char* key) {
  auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

double number_option(const ordered_json& o, const char* key, double fallback, double min, double max) {
  const ordered_json* v = member(o, key);
  if (!v) return fallback;
  if (!v->is_number() || !(v->get<double>() >= min && v->get<double>() <= max))
    throw Error(std::string("the header's interaction option '") + key + "' must be a number from " +
                ordered_json(min).dump() + " to " + ordered_json(max).dump() + " (got " + v->dump() + ")");
  return v->get<double>();
}

int64_t integer_option(const ordered_json& o, const char* key, int64_t fallback, int64_t min, int64_t max) {
  const ordered_json* v = member(o, key);
  if (!v) return fallback;
  if (!v->is_number_integer() || v->get<int64_t>() < min || v->get<int64_t>() > max)
    throw Error(std::string("the header's interaction option '") + key + "' must be a whole number from " +
                std::to_string(min) + " to " + std::to_string(max) + " (got " + v->dump() + ")");
  return v->get<int64_t>();
}

bool bool_option(const ordered_json& o, const char* key, bool fallback) {
  const ordered_json* v = member(o, key);
  if (!v) return fallback;
  if (!v->is_boolean())
    throw Error(std::string("the header's interaction option '") + key + "' must be true or false (got " +
                v->dump() + ")");
  return v->get<bool>();
}

}  // namespace

InteractionOptions recorded_interaction_options(const journal::SessionHeader& header) {
  InteractionOptions o;
  const ordered_json* io = member(header.fields, "interaction");
  if (!io) return o;
  if (!io->is_object()) throw Error("the header's 'interaction' must be an object of options (got " + io->dump() + ")");
  o.pick_radius = number_option(*io, "pick_radius", o.pick_radius, 1e-6, 10);
  o.drag_threshold = number_option(*io, "drag_threshold", o.drag_threshold, 0, 10);
  o.gaze_interval = number_option(*io, "gaze_interval", o.gaze_interval, 0, 3600);
  o.max_layer = static_cast<int>(integer_option(*io, "max_layer", o.max_layer, 0, 1000));
  o.glue_to_unselected = bool_option(*io, "glue_to_unselected", o.glue_to_unselected);
  o.record_hashes = bool_option(*io, "record_hashes", o.record_hashes);
  o.hash_drag_moves = bool_option(*io, "hash_drag_moves", o.hash_drag_moves);
  o.first_seq = integer_option(*io, "first_seq", o.first_seq, 1, int64_t{1} << 53);
  o.self_check = bool_option(*io, "self_check", o.self_check);
  o.max_checks = integer_option(*io, "max_checks", o.max_checks, 0, 1000000);
  if (const ordered_json* f = member(*io, "forbid")) {
    // Without the list a session keeps the full PIP (sessions recorded before exercises could forbid).
    if (!f->is_array()) throw Error("the header's interaction option 'forbid' must be a list of operation or tool names (got " + f->dump() + ")");
    for (const auto& n : *f) {
      if (!n.is_string() || n.get<std::string>().empty())
        throw Error("the header's interaction option 'forbid' must be a list of operation or tool names (got " + n.dump() + " in it)");
      o.forbidden.push_back(n.get<std::string>());
    }
  }
  return o;
}

bool samples_drive_commands(const journal::JournalReader& reader, const InteractionOptions& options) {
  Construction scratch;
  InteractionOptions io = options;
  io.record_hashes = false;  // only the commands are compared
  InteractionLayer layer(scratch, io);
  std::optional<std::string> issued;
  bool answer = false;
  try {
    reader.for_each(0, [&](std::size_t, const journal::Record& r) {
      if (const auto* s = std::get_if<journal::Sample>(&r)) {
        auto out = layer.feed(*s);
        if (!issued && !out.commands.empty()) issued = out.commands.front().command.dump();
        return true;
      }
      if (const auto* c = std::get_if<journal::CommandRecord>(&r)) {
        answer = issued && *issued == c->command.dump();
        return false;
      }
      return true;
    });
  } catch (const Error&) {
    return false;
  }
  return answer;
}

std::string SampleDivergence::describe() const {
  std::ostringstream s;
  if (difference == "extra") {
    s << "the samples give a command that is not recorded (at the sample of record " << record_index << ", seq "
      << seq << ", t " << t << "): " << derived.dump();
    return s.str();
  }
  s << "the samples do not reproduce record " << record_index << " (seq " << seq << ", t " << t << "): ";
  if (difference == "missing") s << "they give no command for " << recorded.dump();
  else if (difference == "hash")
    s << "the state hash after " << recorded.dump() << " is " << derived_hash << ", recorded " << recorded_hash;
  else if (difference == "seq")
    s << "they give " << derived.dump() << " as seq " << derived.value("seq", ordered_json()).dump() << ", recorded "
      << recorded.dump();
  else s << "recorded " << recorded.dump() << ", they give " << derived.dump();
  return s.str();
}

SampleReplayResult replay_samples(const journal::JournalReader& reader, Construction& construction,
                                  const SampleReplayOptions& options, const SampleReplaySinks& sinks) {
  SampleReplayResult result;
  InteractionLayer layer(construction, options.interaction);
  // Derived commands not yet compared with a recorded one, with the index of their sample.
  std::deque<std::pair<std::size_t, journal::CommandRecord>> unmatched;

  auto compare = [&](std::size_t index, const journal::CommandRecord& recorded) -> bool {
    ++result.recorded;
    SampleDivergence d;
    d.record_index = index;
    d.seq = recorded.seq;
    d.t = recorded.t;
    d.recorded = recorded.command;
    if (recorded.hash) d.recorded_hash = *recorded.hash;
    if (unmatched.empty()) {
      d.difference = "missing";
      result.divergence = std::move(d);
      return false;
    }
    const journal::CommandRecord derived = std::move(unmatched.front().second);
    unmatched.pop_front();
    d.derived = derived.command;
    if (derived.hash) d.derived_hash = *derived.hash;
    if (derived.command.dump() != recorded.command.dump()) d.difference = "command";
    else if (derived.seq != recorded.seq) {
      d.difference = "seq";
      d.derived["seq"] = derived.seq;
    } else if (recorded.hash && derived.hash && *recorded.hash != *derived.hash) d.difference = "hash";
    if (!d.difference.empty()) {
      result.divergence = std::move(d);
      return false;
    }
    ++result.compared;
    return true;
  };

  reader.for_each(0, [&](std::size_t index, const journal::Record& record) {
    if (const auto* c = std::get_if<journal::CommandRecord>(&record)) {
      if (!options.compare) return true;
      if (options.until_t && c->t > *options.until_t) {
        result.stopped = true;
        return false;
      }
      return compare(index, *c);
    }
    const auto* s = std::get_if<journal::Sample>(&record);
    if (!s) return true;
    if (options.until_t && s->t > *options.until_t) {
      result.stopped = true;
      return false;
    }
    if (sinks.sample) sinks.sample(*s);
    LayerOutput out;
    try {
      out = layer.feed(*s);
    } catch (const Error& e) {
      result.warnings.push_back("record " + std::to_string(index) + " (" + s->device + ", t " +
                                ordered_json(s->t).dump() + ") was refused: " + e.what());
      return true;
    }
    ++result.samples;
    result.last_t = s->t;
    for (std::size_t i = 0; i < out.commands.size(); ++i) {
      ++result.derived;
      result.last_seq = out.commands[i].seq;
      if (sinks.command) sinks.command(DerivedCommand{out.commands[i], out.outcomes[i]});
      if (options.compare) unmatched.emplace_back(index, out.commands[i]);
    }
    for (const auto& e : out.events) {
      ++result.events;
      if (sinks.event) sinks.event(e);
    }
    if (options.until_seq && result.last_seq >= *options.until_seq) {
      result.stopped = true;
      return false;
    }
    return true;
  });
  if (options.compare && !result.divergence && !unmatched.empty() && !result.stopped) {
    SampleDivergence d;
    d.difference = "extra";
    d.record_index = unmatched.front().first;
    d.seq = unmatched.front().second.seq;
    d.t = unmatched.front().second.t;
    d.derived = unmatched.front().second.command;
    result.divergence = std::move(d);
  }
  return result;
}

}  // namespace c3d::interaction
