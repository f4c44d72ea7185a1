#pragma once
// Helpers of the replay tests: an in-memory journal (a JournalReader over
// vectors), a recorder that applies commands to a Construction and journals
// each with the state hash after it, and a JSON Lines writer of session.md's
// interchange form for the command-line tests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/construction_snapshot.h"
#include "c3d/core/errors.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"
#include "c3d/core/state_hash.h"

namespace c3d::test {

/// A journal held in memory.
class MemoryJournal : public journal::JournalReader {
 public:
  journal::SessionHeader session_header;
  std::vector<journal::Record> records;
  std::vector<journal::Checkpoint> checkpoints;  // ascending seq

  journal::SessionHeader header() const override { return session_header; }
  std::size_t record_count() const override { return records.size(); }
  void for_each(std::size_t first,
                const std::function<bool(std::size_t, const journal::Record&)>& fn) const override {
    for (std::size_t i = first; i < records.size(); ++i)
      if (!fn(i, records[i])) return;
  }
  std::optional<journal::Checkpoint> checkpoint_at_or_before(int64_t seq) const override {
    std::optional<journal::Checkpoint> out;
    for (const auto& c : checkpoints)
      if (c.seq <= seq) out = c;
    return out;
  }
  std::optional<std::size_t> index_of_command(int64_t seq) const override {
    for (std::size_t i = 0; i < records.size(); ++i)
      if (const auto* c = std::get_if<journal::CommandRecord>(&records[i]); c && c->seq == seq)
        return i;
    return std::nullopt;
  }

  /// The command record of `seq` (it must exist).
  journal::CommandRecord& command(int64_t seq) {
    return std::get<journal::CommandRecord>(records.at(*index_of_command(seq)));
  }
  std::size_t command_count() const {
    return static_cast<std::size_t>(std::count_if(records.begin(), records.end(), [](const auto& r) {
      return std::holds_alternative<journal::CommandRecord>(r);
    }));
  }
};

/// Records a session the way the live runtime would: every accepted command
/// with the state hash after it, samples between them, the clock advancing
/// by `dt` per record.
class SessionRecorder {
 public:
  explicit SessionRecorder(MemoryJournal& journal, double dt = 0.125)
      : journal_(journal), dt_(dt) {}

  Construction& construction() { return c_; }
  double now() const { return t_; }

  /// Applies the command; journals it if accepted. Returns whether it was.
  bool command(const nlohmann::ordered_json& command) {
    try {
      c_.apply(nlohmann::json(command));
    } catch (const CommandError&) {
      return false;
    }
    journal::CommandRecord r;
    r.t = tick();
    r.seq = ++seq_;
    r.command = command;
    r.hash = state_hash(c_);
    journal_.records.push_back(r);
    hashes.push_back(*r.hash);
    return true;
  }
  bool command(const std::string& text) { return command(nlohmann::ordered_json::parse(text)); }

  void sample(const std::string& device, const Vec3& pos, int64_t buttons = 0) {
    journal::Sample s;
    s.t = tick();
    s.device = device;
    s.pos = pos;
    s.buttons = buttons;
    journal_.records.push_back(s);
  }
  void event(const std::string& key, const nlohmann::ordered_json& data) {
    journal_.records.push_back(journal::EventRecord{tick(), key, data});
  }
  /// A checkpoint of the current state, as the journal recorder would write it.
  void checkpoint() {
    journal_.checkpoints.push_back({seq_, ConstructionSnapshot::capture(c_), state_hash(c_)});
  }
  int64_t seq() const { return seq_; }

  std::vector<std::string> hashes;  // after each command, by seq - 1

 private:
  double tick() { return t_ += dt_; }
  MemoryJournal& journal_;
  double dt_;
  double t_ = 0;
  int64_t seq_ = 0;
  Construction c_;
};

/// session.md's JSON Lines form of the journal (header, then one record a line).
inline std::string to_jsonl(const MemoryJournal& j) {
  std::ostringstream out;
  nlohmann::ordered_json header{{"format", "c3d-session"}, {"version", 1}};
  for (const auto& [k, v] : j.session_header.fields.items()) header[k] = v;
  out << header.dump() << "\n";
  for (const auto& r : j.records) {
    nlohmann::ordered_json line;
    if (const auto* s = std::get_if<journal::Sample>(&r)) {
      line["t"] = s->t;
      line["sample"] = {{"device", s->device},
                        {"pos", {s->pos.x(), s->pos.y(), s->pos.z()}},
                        {"rot", s->rot},
                        {"buttons", s->buttons}};
    } else if (const auto* c = std::get_if<journal::CommandRecord>(&r)) {
      line["t"] = c->t;
      line["command"] = c->command;
      line["seq"] = c->seq;
      if (c->hash) line["hash"] = *c->hash;
    } else {
      const auto& e = std::get<journal::EventRecord>(r);
      line["t"] = e.t;
      line[e.key] = e.data;
    }
    out << line.dump() << "\n";
  }
  return out.str();
}

/// A small deterministic generator (64-bit LCG) for sessions that do not
/// depend on the standard library's distributions.
class Lcg {
 public:
  explicit Lcg(uint64_t seed) : x_(seed) {}
  uint64_t next() { return x_ = x_ * 6364136223846793005ull + 1442695040888963407ull; }
  /// Uniform in [0, n).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>((next() >> 33) % n); }
  /// Uniform in [lo, hi), on a 1/1024 grid so that values print short.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(below(1024)) / 1024.0;
  }

 private:
  uint64_t x_;
};

}  // namespace c3d::test
