// Checkpoints (seek): a restored construction has the
// captured state hash, and every later command - undos reaching before the
// checkpoint and drags continuing across it included - gives the recorded
// hashes; seeking starts from the latest checkpoint before the stop; corrupt
// or hostile checkpoints are refused with an error and never used.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "c3d/core/construction_snapshot.h"
#include "c3d/core/journal/replay.h"
#include "replay_test_support.h"
#include "test_helpers.h"

namespace c3d {
namespace {

using journal::ReplayOptions;
using journal::ReplayResult;
using test::MemoryJournal;
using test::SessionRecorder;

/// The JSON of a snapshot (after its first line) and a snapshot of a JSON
/// text with a correct digest, for edits that get past the digest.
std::string body_of(const std::string& snapshot) { return snapshot.substr(snapshot.find('\n') + 1); }
std::string sealed(const std::string& body) {
  return "c3d-construction-snapshot 1 " + sha256_hex(body) + "\n" + body;
}

/// Applies the journal's commands after `seq` to `c`, expecting each
/// recorded hash; returns how many matched before the first that did not.
std::size_t continue_from(Construction& c, ConstructionSnapshot& snapshot, MemoryJournal& j,
                          int64_t seq) {
  std::size_t matched = 0;
  for (std::size_t i = *j.index_of_command(seq) + 1; i < j.records.size(); ++i) {
    const auto* r = std::get_if<journal::CommandRecord>(&j.records[i]);
    if (!r) continue;
    const nlohmann::json command(r->command);
    snapshot.prepare(command);
    c.apply(command);
    if (state_hash(c) != *r->hash) {
      ADD_FAILURE() << "after the checkpoint at seq " << seq << ", seq " << r->seq << " ("
                    << r->command.dump() << ") gives another hash";
      return matched;
    }
    ++matched;
  }
  return matched;
}

TEST(ConstructionSnapshot, RestoreGivesTheCapturedHashForEveryExampleScene) {
  const std::filesystem::path dir = std::filesystem::path(C3D_SOURCE_DIR) / "recordings" / "scenes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".jsonl") continue;
    ++scenes;
    Construction c;
    test::run_scene(c, test::read_file(entry.path()));
    const std::string bytes = ConstructionSnapshot::capture(c);
    Construction r;
    auto snapshot = ConstructionSnapshot::restore(r, bytes);
    EXPECT_EQ(state_hash(r), state_hash(c)) << entry.path();
    EXPECT_EQ(construction_to_text(r), construction_to_text(c)) << entry.path();
    // Undo everything in both: the same hashes all the way back.
    while (c.can_undo()) {
      const nlohmann::json undo = {{"op", "undo"}};
      snapshot.prepare(undo);
      r.apply(undo);
      c.apply(undo);
      ASSERT_EQ(state_hash(r), state_hash(c)) << entry.path() << " at undo position " << c.undo_position();
    }
    EXPECT_EQ(snapshot.pending(), 0u);
    while (c.can_redo()) {
      const nlohmann::json redo = {{"op", "redo"}};
      snapshot.prepare(redo);
      r.apply(redo);
      c.apply(redo);
      ASSERT_EQ(state_hash(r), state_hash(c)) << entry.path();
    }
  }
  EXPECT_GE(scenes, 5);
}

TEST(ConstructionSnapshot, AnIntersectionWhoseProbeMisleadsIsRebuiltFromItsPreviousValue) {
  // i follows part 0 of two cylinders through moves and a drag; j1 is part 1.
  Construction c;
  test::run_scene(c, R"({"op":"point","id":"X0","at":[-3,0,0]}
{"op":"point","id":"X1","at":[3,0,0]}
{"op":"point","id":"Z0","at":[0,0,-3]}
{"op":"point","id":"Z1","at":[0,0,3]}
{"op":"cylinder","id":"cx","axis":["X0","X1"],"radius":1.0}
{"op":"cylinder","id":"cz","axis":["Z0","Z1"],"radius":0.5}
{"op":"intersect","id":"i","of":["cx","cz"]}
{"op":"move","id":"Z1","to":[0.1,0,3]}
{"op":"move","id":"Z1","to":[0.2,0.1,3],"drag":"g"}
{"op":"move","id":"Z1","to":[0.3,0.1,3],"drag":"g"}
{"op":"move","id":"Z0","to":[-0.2,0,-3]}
{"op":"intersect","id":"j1","of":["cx","cz"],"index":1}
)");
  auto without_id = [&](const char* id) {
    auto j = test::object_json(c, id);
    j.erase("id");
    return j.dump();
  };
  ASSERT_NE(without_id("i"), without_id("j1"));
  // Point every version of i's probe at part 1: the cheap rebuild picks the
  // wrong part, and the rebuild must fall back to the previous versions.
  nlohmann::json body = nlohmann::json::parse(body_of(ConstructionSnapshot::capture(c)));
  int i_def = -1, j1_def = -1;
  for (std::size_t d = 0; d < body["definitions"].size(); ++d) {
    if (body["definitions"][d]["id"] == "i") i_def = static_cast<int>(d);
    if (body["definitions"][d]["id"] == "j1") j1_def = static_cast<int>(d);
  }
  nlohmann::json wrong;
  for (const auto& e : body["evaluations"])
    if (e.contains("definition") && e["definition"] == j1_def) wrong = e["probe"];
  ASSERT_TRUE(wrong.is_array());
  int misled = 0;
  for (auto& e : body["evaluations"])
    if (e.contains("definition") && e["definition"] == i_def) e["probe"] = wrong, ++misled;
  EXPECT_GE(misled, 3);
  Construction r;
  auto snapshot = ConstructionSnapshot::restore(r, sealed(body.dump()), state_hash(c));
  EXPECT_EQ(construction_to_text(r), construction_to_text(c));
  while (c.can_undo()) {
    const nlohmann::json undo = {{"op", "undo"}};
    snapshot.prepare(undo);
    r.apply(undo);
    c.apply(undo);
    ASSERT_EQ(state_hash(r), state_hash(c)) << c.undo_position();
  }
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override { test::record_session(rec, 70, 777, /*checkpoint_every=*/9); }
  MemoryJournal journal;
  SessionRecorder rec{journal};
};

TEST_F(CheckpointTest, ReplayFromEveryCheckpointGivesTheRecordedHashes) {
  ASSERT_GE(journal.checkpoints.size(), 8u);
  std::size_t pending_at_restore = 0, undos_before = 0;
  for (const auto& cp : journal.checkpoints) {
    Construction c;
    auto snapshot = ConstructionSnapshot::restore(c, cp.state, cp.hash);
    ASSERT_EQ(state_hash(c), cp.hash) << "checkpoint at seq " << cp.seq;
    ASSERT_EQ(state_hash(c), rec.hashes[cp.seq - 1]);
    pending_at_restore += snapshot.pending();
    // Do the later commands undo past the checkpoint?
    int64_t depth = 0, min_depth = 0;
    for (int64_t s = cp.seq + 1; s <= rec.seq(); ++s) {
      const auto& op = journal.command(s).command["op"];
      depth += op == "undo" ? -1 : 1;
      min_depth = std::min(min_depth, depth);
    }
    undos_before += min_depth < 0;
    EXPECT_EQ(continue_from(c, snapshot, journal, cp.seq), static_cast<std::size_t>(rec.seq() - cp.seq));
  }
  EXPECT_GT(undos_before, 2u) << "the session should undo past some checkpoints";
  EXPECT_GT(pending_at_restore, 0u) << "some history geometry should be rebuilt lazily";
}

TEST_F(CheckpointTest, CaptureOfARestoredConstructionIsTheSameBytes) {
  const auto& cp = journal.checkpoints.back();
  Construction c;
  auto snapshot = ConstructionSnapshot::restore(c, cp.state);
  if (snapshot.pending() > 0) {
    EXPECT_THROW(ConstructionSnapshot::capture(c), SnapshotError);
  }
  snapshot.materialize_all();
  EXPECT_EQ(snapshot.pending(), 0u);
  EXPECT_EQ(ConstructionSnapshot::capture(c), cp.state);
}

TEST_F(CheckpointTest, CaptureRefusesGeometryNotRebuiltEvenAfterTheHandleIsGone) {
  // The mark of a pending rebuild is on the evaluation itself (not a reason
  // text, not the handle): a capture sees it whoever holds the construction.
  int tested = 0;
  for (const auto& cp : journal.checkpoints) {
    Construction c;
    std::size_t pending = 0;
    {
      auto snapshot = ConstructionSnapshot::restore(c, cp.state);
      pending = snapshot.pending();
    }
    if (pending == 0) continue;
    ++tested;
    EXPECT_THROW(ConstructionSnapshot::capture(c), SnapshotError) << "seq " << cp.seq;
  }
  EXPECT_GT(tested, 0);
  // Once rebuilt, nothing is pending: a restored construction captures to
  // the same bytes.
  Construction c;
  auto snapshot = ConstructionSnapshot::restore(c, journal.checkpoints.back().state);
  snapshot.materialize_all();
  EXPECT_EQ(ConstructionSnapshot::capture(c), journal.checkpoints.back().state);
}

TEST_F(CheckpointTest, SeekStartsFromTheLatestCheckpointBeforeTheStop) {
  for (int64_t n : {int64_t{5}, int64_t{9}, int64_t{40}, int64_t{47}, rec.seq()}) {
    Construction c;
    const ReplayResult r = journal::replay(journal, c, ReplayOptions{.until_seq = n, .seek = true});
    const auto cp = journal.checkpoint_at_or_before(n);
    EXPECT_EQ(r.status, n == rec.seq() ? ReplayResult::Status::Stopped : ReplayResult::Status::Stopped);
    EXPECT_EQ(r.checkpoint_seq, cp ? std::optional<int64_t>(cp->seq) : std::nullopt) << n;
    EXPECT_EQ(r.commands, static_cast<std::size_t>(n - (cp ? cp->seq : 0))) << n;
    EXPECT_TRUE(r.checkpoint_error.empty()) << r.checkpoint_error;
    EXPECT_EQ(state_hash(c), rec.hashes[n - 1]) << n;
    EXPECT_EQ(r.last_seq, n);
  }
  // By time, and to the end.
  const double t = journal.command(44).t + 0.01;
  Construction a;
  const ReplayResult ra = journal::replay(journal, a, ReplayOptions{.until_t = t, .seek = true});
  EXPECT_EQ(ra.checkpoint_seq, journal.checkpoint_at_or_before(44)->seq);
  EXPECT_EQ(ra.last_seq, 44);
  EXPECT_EQ(state_hash(a), rec.hashes[43]);
  Construction b;
  const ReplayResult rb = journal::replay(journal, b, ReplayOptions{.verify = true, .seek = true});
  EXPECT_EQ(rb.status, ReplayResult::Status::Finished);
  EXPECT_EQ(rb.checkpoint_seq, journal.checkpoints.back().seq);
  EXPECT_EQ(rb.verified, static_cast<std::size_t>(rec.seq() - journal.checkpoints.back().seq));
  EXPECT_EQ(state_hash(b), rec.hashes.back());
  // The construction goes on with undo after the replayer is gone.
  Construction full;
  journal::replay(journal, full);
  while (full.can_undo()) {
    b.apply({{"op", "undo"}});
    full.apply({{"op", "undo"}});
    ASSERT_EQ(state_hash(b), state_hash(full)) << full.undo_position();
  }
}

TEST_F(CheckpointTest, VerifyChecksTheCheckpointsItPasses) {
  Construction ok;
  EXPECT_EQ(journal::replay(journal, ok, ReplayOptions{.verify = true}).status, ReplayResult::Status::Finished);
  journal.checkpoints[3].hash = std::string(64, 'a');
  Construction c;
  const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true});
  ASSERT_TRUE(r.divergence);
  EXPECT_EQ(r.divergence->reason, journal::Divergence::Reason::CheckpointMismatch);
  EXPECT_EQ(r.divergence->seq, journal.checkpoints[3].seq);
  EXPECT_EQ(r.divergence->expected, std::string(64, 'a'));
}

TEST_F(CheckpointTest, ACheckpointThatDoesNotRestoreIsSkipped) {
  // Its state damaged (one coordinate of a stored point): the seek falls
  // back to the start and still gets it right.
  auto& cp = journal.checkpoints.back();
  const auto pos = cp.state.find("\"value\":[[");
  ASSERT_NE(pos, std::string::npos);
  cp.state.insert(pos + 10, "1");
  EXPECT_THROW(
      {
        Construction x;
        ConstructionSnapshot::restore(x, cp.state);
      },
      SnapshotError);
  Construction c;
  const ReplayResult r = journal::replay(journal, c, ReplayOptions{.verify = true, .seek = true});
  EXPECT_EQ(r.status, ReplayResult::Status::Finished);
  EXPECT_FALSE(r.checkpoint_seq);
  EXPECT_NE(r.checkpoint_error.find("checkpoint: "), std::string::npos) << r.checkpoint_error;
  EXPECT_EQ(r.verified, static_cast<std::size_t>(rec.seq()));
  EXPECT_EQ(state_hash(c), rec.hashes.back());
  // A checkpoint whose hash is not its command's is not used either.
  journal.checkpoints.back() = journal.checkpoints[journal.checkpoints.size() - 2];
  journal.checkpoints.back().seq += 1;
  Construction d;
  const ReplayResult rd = journal::replay(journal, d, ReplayOptions{.seek = true});
  EXPECT_FALSE(rd.checkpoint_seq);
  EXPECT_NE(rd.checkpoint_error.find("has hash"), std::string::npos) << rd.checkpoint_error;
  EXPECT_EQ(state_hash(d), rec.hashes.back());
}

TEST_F(CheckpointTest, HostileStatesAreRefusedAndLeaveTheConstructionEmpty) {
  const std::string good = body_of(journal.checkpoints[4].state);
  ASSERT_EQ(sealed(good), journal.checkpoints[4].state);
  auto refused = [&](const std::string& bytes, const std::string& why) {
    Construction c;
    test::run_scene(c, R"({"op":"point","id":"Old","at":[1,2,3]})");
    try {
      ConstructionSnapshot::restore(c, bytes);
      ADD_FAILURE() << why << ": restored";
    } catch (const SnapshotError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("checkpoint: ", 0), 0u) << e.what();
    }
    EXPECT_EQ(c.size(), 0u) << why;
    EXPECT_EQ(c.undo_position(), 0u) << why;
    EXPECT_EQ(state_hash(c), state_hash(Construction())) << why;
  };
  refused("", "empty");
  refused("not json", "not JSON");
  refused(journal.checkpoints[4].state.substr(0, good.size() / 2), "truncated");
  refused("c3d-construction-snapshot 1 " + std::string(64, '0') + "\n" + good, "wrong digest");
  refused("c3d-construction-snapshot 99 x\n{}", "future version");
  refused(sealed("not json"), "not JSON after the first line");
  refused(sealed("[1,2,3]"), "not an object");
  refused(sealed(R"({"format":"c3d-construction-snapshot","version":99})"), "future version inside");
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return sealed(s);
  };
  refused(edited("\"op\":\"point\"", "\"op\":\"pwned'; DROP TABLE\""), "unknown op");
  refused(edited("\"cursor\":", "\"cursor\":1000000"), "cursor out of range");
  refused(edited("\"slots\":[[", "\"slots\":[[99999999,"), "definition index out of range");
  refused(edited("\"previous\":", "\"previous\":1000000,\"x\":"), "previous out of range");
  refused(edited("\"slot_ids\":[\"", "\"slot_ids\":[\"Y"), "slot of another id");
  refused(edited("[\"ref\",", "[\"vec3\","), "field of the wrong type");
  // A rebuilt geometry that does not match its fingerprint: refused at
  // restore (live) or when rebuilt (history only), never used.
  for (std::size_t at = good.find("\"fingerprint\":\""); at != std::string::npos;
       at = good.find("\"fingerprint\":\"", at + 1)) {
    std::string s = good;
    s[at + 15] = s[at + 15] == '0' ? '1' : '0';
    Construction c;
    EXPECT_THROW(
        {
          auto snapshot = ConstructionSnapshot::restore(c, sealed(s));
          snapshot.materialize_all();
        },
        SnapshotError);
  }
  // Random single-byte edits: the digest refuses them (a repeated character
  // aside). Resealed, each either restores to the recorded hash or is
  // refused; none crashes or leaves a half-restored construction.
  test::Lcg rng(4242);
  int restored = 0, resealed_restored = 0;
  for (int k = 0; k < 150; ++k) {
    std::string s = good;
    const std::size_t at = rng.below(s.size());
    const char was = s[at];
    s[at] = "0123456789-\",[]{}:aez"[rng.below(21)];
    for (const bool reseal : {false, true}) {
      Construction c;
      try {
        auto snapshot = ConstructionSnapshot::restore(
            c, reseal ? sealed(s) : "c3d-construction-snapshot 1 " + sha256_hex(good) + "\n" + s,
            journal.checkpoints[4].hash);
        snapshot.materialize_all();
        EXPECT_EQ(state_hash(c), journal.checkpoints[4].hash);
        (reseal ? resealed_restored : restored) += 1;
        if (!reseal) {
          EXPECT_EQ(s[at], was);
        }
      } catch (const SnapshotError&) {
      }
    }
  }
  EXPECT_LT(restored, 15);
  EXPECT_LT(resealed_restored, 150);
}

}  // namespace
}  // namespace c3d
