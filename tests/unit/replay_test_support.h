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

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "c3d/core/construction.h"
#include "c3d/core/construction_snapshot.h"
#include "c3d/core/errors.h"
#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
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
  std::vector<int64_t> checkpoint_seqs() const override {
    std::vector<int64_t> out;
    for (const auto& c : checkpoints) out.push_back(c.seq);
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

/// session.md's JSON Lines form of the journal, as the journal writes it
/// (session_jsonl.h: canonical lines, checkpoints after their commands).
inline std::string to_jsonl(const MemoryJournal& j) {
  std::ostringstream out;
  journal::write_session_jsonl(j, out);
  return out.str();
}

/// The journal as a SQLite journal at `path` (sqlite_journal.h).
inline void write_sqlite(const MemoryJournal& j, const std::string& path) {
  journal::SqliteJournalWriter w(path);
  w.write_header(j.session_header);
  std::size_t next_checkpoint = 0;
  for (const auto& r : j.records) {
    w.append(r);
    if (const auto* c = std::get_if<journal::CommandRecord>(&r))
      while (next_checkpoint < j.checkpoints.size() && j.checkpoints[next_checkpoint].seq == c->seq)
        w.append_checkpoint(j.checkpoints[next_checkpoint++]);
  }
  w.close();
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

/// Free points, lines, a plane, circles, two cylinders and their
/// intersection curve with a point, frame and curvature on it, a helix.
inline const char* const kSceneCommands[] = {
    R"({"op":"point","id":"X0","at":[-3,0,0]})",
    R"({"op":"point","id":"X1","at":[3,0,0]})",
    R"({"op":"point","id":"Z0","at":[0,0,-3]})",
    R"({"op":"point","id":"Z1","at":[0,0,3]})",
    R"({"op":"cylinder","id":"cx","axis":["X0","X1"],"radius":1.0})",
    R"({"op":"cylinder","id":"cz","axis":["Z0","Z1"],"radius":0.5})",
    R"({"op":"intersect","id":"i","of":["cx","cz"],"index":2})",
    R"({"op":"point_on","id":"P","object":"i","near":[0.46,0.19,0.98]})",
    R"({"op":"frenet_frame","id":"F","curve":"i","point":"P"})",
    R"({"op":"curvature","id":"K","curve":"i","point":"P"})",
    R"({"op":"point","id":"A","at":[0,0,0]})",
    R"({"op":"point","id":"B","at":[0,0.5,1]})",
    R"({"op":"point","id":"Q","at":[2,0,0]})",
    R"({"op":"line","id":"ax","through":["A","B"]})",
    R"({"op":"helix","id":"h","axis":"ax","point":"Q","parameter":0.5,"angle":360})",
    R"({"op":"length","id":"L","of":"h"})",
    R"({"op":"plane","id":"pl","through":["A","Q","B"]})",
    R"({"op":"sphere","id":"s","center":"A","point":"Q"})",
    R"({"op":"intersect","id":"c","of":["s","pl"]})",
    R"({"op":"midpoint","id":"M","of":["Q","B"]})",
};

/// Records the scene, then `steps` commands drawn from moves of free points,
/// sets, deletes, undo bursts and redos (rejected ones are not journaled, as
/// in a live session), with pen samples and a selection event in between.
/// A checkpoint every `checkpoint_every` commands if non-zero.
inline void record_session(SessionRecorder& rec, int steps, uint64_t seed, int checkpoint_every = 0) {
  auto maybe_checkpoint = [&] {
    if (checkpoint_every > 0 && rec.seq() % checkpoint_every == 0) rec.checkpoint();
  };
  for (const char* c : kSceneCommands) {
    EXPECT_TRUE(rec.command(std::string(c))) << c;
    maybe_checkpoint();
  }
  test::Lcg rng(seed);
  const char* const points[] = {"X0", "X1", "Z0", "Z1", "A", "B", "Q"};
  const Vec3 home[] = {{-3, 0, 0}, {3, 0, 0}, {0, 0, -3}, {0, 0, 3}, {0, 0, 0}, {0, 0.5, 1}, {2, 0, 0}};
  int drag = 0;
  for (int step = 0; step < steps; ++step) {
    rec.sample("pen0", Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 2)),
               static_cast<int64_t>(rng.below(2)));
    const std::size_t what = rng.below(12);
    nlohmann::ordered_json cmd;
    auto move = [&](std::size_t p) {
      const Vec3 to = home[p] + Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
      return nlohmann::ordered_json{{"op", "move"}, {"id", points[p]}, {"to", {to.x(), to.y(), to.z()}}};
    };
    if (what < 4) {
      cmd = move(rng.below(7));
    } else if (what == 4) {
      // A drag: its moves merge into one undo step, checkpoints in between.
      const std::size_t p = rng.below(7), n = 1 + rng.below(4);
      std::string token = "drag";  // (not "d" + to_string: GCC 12 -Wrestrict false positive)
      token += std::to_string(++drag);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        auto m = move(p);
        m["drag"] = token;
        if (rec.command(m)) maybe_checkpoint();
      }
      cmd = move(p);
      cmd["drag"] = token;
    } else if (what == 5) {
      cmd = {{"op", "set"}, {"id", "cx"}, {"radius", rng.uniform(0.8, 1.2)}};
    } else if (what == 6) {
      cmd = {{"op", "set"}, {"id", "h"}, {"parameter", rng.uniform(0.2, 0.8)}};
    } else if (what == 7) {
      const char* const doomed[] = {"K", "L", "M", "P", "c"};
      cmd = {{"op", "delete"}, {"id", doomed[rng.below(5)]}};
    } else if (what < 10) {
      // A burst of undos, often reaching back past a checkpoint.
      const std::size_t n = 1 + rng.below(5);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        rec.command(std::string(R"({"op":"undo"})"));
        maybe_checkpoint();
      }
      cmd = {{"op", "undo"}};
    } else {
      cmd = {{"op", "redo"}};
    }
    if (rec.command(cmd)) maybe_checkpoint();
    if (step % 7 == 0) rec.event("selection", {{"user", 0}, {"ids", {"P"}}});
  }
}

}  // namespace c3d::test
