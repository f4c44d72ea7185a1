// Hostile and broken files: truncated or garbage journals, other versions,
// other applications, edited schemas, impossible values, SQL-looking names.
// Each gets a JournalError with a sentence, never a crash, another exception
// type, or unbounded time or memory.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal/sqlite_sample_codec.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

/// Everything a tool would do with the file. Returns "" when all of it
/// worked, else the JournalError's message (any other exception fails).
std::string use(const std::string& path) {
  try {
    auto r = open_journal_reader(path);
    std::size_t n = 0;
    r->for_each(0, [&](std::size_t, const Record&) { return ++n > 0; });
    for (int64_t seq : r->checkpoint_seqs()) r->checkpoint_at_or_before(seq);
    if (auto* s = dynamic_cast<SqliteJournalReader*>(r.get())) {
      const VerifyReport v = verify_journal(*s);
      if (!v.intact) return "verify: " + v.message;
      if (s->integrity_check() != "ok") return "integrity: " + s->integrity_check();
    }
    return "";
  } catch (const JournalError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not a JournalError: " << e.what();
    return e.what();
  }
}

class JournalHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    SessionData s = make_session(1.0, 2);
    s.checkpoints.push_back({2, "state", std::string(64, 'b')});
    write_sqlite(dir.file("good.sqlite"), s, 200);
    good = read_file(dir.file("good.sqlite"));
  }
  std::string edited(const std::string& sql) {
    const std::string path = dir.file(numbered("e"));
    write_file(path, good);
    RawDb(path).exec(sql);
    return path;
  }
  std::string with_bytes(const std::string& bytes) {
    const std::string path = dir.file(numbered("b"));
    write_file(path, bytes);
    return path;
  }
  /// prefix + a counter (built step by step: GCC 12 warns falsely, bug 105329,
  /// on "literal" + std::to_string() + "literal").
  std::string numbered(const char* prefix) {
    std::string name = prefix;
    name += std::to_string(n++);
    return name;
  }
  TempDir dir;
  std::string good;
  int n = 0;
};

#define EXPECT_REFUSED(path, says)                                         \
  do {                                                                     \
    const std::string what_ = use(path);                                   \
    EXPECT_NE(what_, "") << "accepted";                                    \
    EXPECT_NE(what_.find(says), std::string::npos) << what_;               \
  } while (0)

TEST_F(JournalHostile, TheGoodJournalIsFine) { EXPECT_EQ(use(dir.file("good.sqlite")), ""); }

TEST_F(JournalHostile, TruncatedJournals) {
  for (std::size_t size : {std::size_t{0}, std::size_t{15}, std::size_t{100}, std::size_t{4096},
                           std::size_t{8192 + 17}, good.size() / 2, good.size() - 4096,
                           good.size() - 1})
    EXPECT_NE(use(with_bytes(good.substr(0, size))), "") << "truncated to " << size;
}

TEST_F(JournalHostile, Garbage) {
  Rng rng(7);
  for (std::size_t size : {1, 16, 100, 4096, 65536}) {
    std::string g(size, '\0');
    for (auto& c : g) c = static_cast<char>(rng.next());
    EXPECT_NE(use(with_bytes(g)), "");
    EXPECT_NE(use(with_bytes("SQLite format 3" + std::string(1, '\0') + g)), "");
  }
  EXPECT_REFUSED(with_bytes("hello\n"), "line 1");
}

TEST_F(JournalHostile, RandomlyCorruptedPages) {
  // Bytes that hold something (a page's unused space is zeros, where a flip
  // may change nothing).
  std::vector<std::size_t> used;
  for (std::size_t i = 100; i < good.size(); ++i)
    if (good[i] != 0) used.push_back(i);
  Rng rng(8);
  int refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string bad = good;
    for (int k = 0; k < 1 + trial % 5; ++k)
      bad[used[rng.below(used.size())]] ^= static_cast<char>(1 + rng.below(255));
    if (use(with_bytes(bad)) != "") ++refused;
  }
  // Most must be found (a flip in a stale cell or a free block may not matter).
  EXPECT_GT(refused, 40);
}

TEST_F(JournalHostile, OtherVersionsAndApplications) {
  EXPECT_REFUSED(edited("UPDATE schema_version SET version = 3"), "newer than this build");
  // A version-2 file that says it is version 1: the migration runs on
  // tables it does not expect and the chunks are refused.
  EXPECT_REFUSED(edited("UPDATE schema_version SET version = 1"), "corrupt");
  EXPECT_REFUSED(edited("UPDATE schema_version SET version = 0"), "not a c3d journal");
  EXPECT_REFUSED(edited("INSERT INTO schema_version VALUES (1)"), "two schema versions");
  EXPECT_REFUSED(edited("UPDATE schema_version SET version = 'one'"), "not an integer");
  EXPECT_REFUSED(edited("PRAGMA application_id = 42"), "another application");
  const std::string plain = dir.file("plain.sqlite");
  RawDb(plain).exec("CREATE TABLE t (x)");  // creates the file
  EXPECT_REFUSED(plain, "another application");
}

TEST_F(JournalHostile, EditedSchemas) {
  EXPECT_REFUSED(edited("CREATE VIEW v AS SELECT 1"), "unexpected view");
  EXPECT_REFUSED(edited("CREATE TRIGGER tr AFTER INSERT ON events BEGIN SELECT 1; END"),
                 "unexpected trigger");
  EXPECT_REFUSED(edited("CREATE INDEX i ON commands (t)"), "unexpected index");
  EXPECT_REFUSED(edited("DROP TABLE events"), "missing");
  EXPECT_REFUSED(edited("ALTER TABLE events ADD COLUMN extra"), "unexpected table 'events'");
  EXPECT_REFUSED(edited("DROP TABLE schema_version; CREATE VIEW schema_version AS "
                        "WITH RECURSIVE n(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM n) "
                        "SELECT x AS version FROM n"),
                 "no schema version");
  EXPECT_REFUSED(edited("DELETE FROM header"), "no session header");
  EXPECT_REFUSED(edited("UPDATE meta SET value = 'md5' WHERE name = 'digest'"), "unknown digest");
}

TEST_F(JournalHostile, ImpossibleValues) {
  EXPECT_REFUSED(edited("UPDATE commands SET t = 'soon' WHERE seq = 1"), "not a number");
  EXPECT_REFUSED(edited("UPDATE commands SET t = 9e999 WHERE seq = 1"), "not a finite number");
  EXPECT_REFUSED(edited("UPDATE commands SET command = '[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]' WHERE seq = 1"),
                 "nested too deeply");
  EXPECT_REFUSED(edited("UPDATE commands SET command = '{\"op\":' WHERE seq = 1"), "malformed JSON");
  EXPECT_REFUSED(edited("UPDATE commands SET command = X'7b22ff227d' WHERE seq = 1"), "text");
  EXPECT_REFUSED(edited("UPDATE commands SET digest = X'00' WHERE seq = 1"), "32-byte digest");
  EXPECT_REFUSED(edited("UPDATE events SET name = 'x''); DROP TABLE events; --'"), "not a key");
  EXPECT_REFUSED(edited("UPDATE devices SET name = 'pen0; DROP TABLE devices' WHERE id = 1"),
                 "not a name");
  EXPECT_REFUSED(edited("UPDATE sample_chunks SET count = 1099511627776"), "sample count");
  EXPECT_REFUSED(edited("UPDATE sample_chunks SET count = count + 1"), "sample chunk");
  EXPECT_REFUSED(edited("UPDATE sample_chunks SET count = count - 1"), "sample chunk");
  EXPECT_REFUSED(edited("UPDATE sample_chunks SET data = X''"), "sample chunk");
  EXPECT_REFUSED(edited("UPDATE sample_chunks SET last_idx = 9223372036854775807"), "out of range");
  EXPECT_REFUSED(edited("UPDATE commands SET idx = idx + 1000000 WHERE seq = 2"), "missing");
  EXPECT_REFUSED(edited("UPDATE events SET idx = (SELECT idx FROM commands WHERE seq = 1)"),
                 "stored twice");
  EXPECT_REFUSED(edited("DELETE FROM devices WHERE id = 2"), "unknown device");
  EXPECT_REFUSED(edited("UPDATE checkpoints SET hash = 'no hash!'"), "not a hash");
}

TEST_F(JournalHostile, NonFinitePosesAndNonUnitRotations) {
  for (int which = 0; which < 3; ++which) {
    const std::string path = dir.file("pose" + std::to_string(which) + ".sqlite");
    write_file(path, good);
    {
      RawDb db(path);
      auto chunks = load_chunks(db);
      auto& s = chunks[0].samples[3].pose;
      if (which == 0) s[1] = std::numeric_limits<double>::quiet_NaN();
      if (which == 1) s[2] = -std::numeric_limits<double>::infinity();
      if (which == 2) s[3] = 3.0;
      store_chunks(db, chunks);
    }
    EXPECT_REFUSED(path, which == 2 ? "not a unit quaternion" : "not finite");
    const VerifyReport v = verify_journal(SqliteJournalReader(path));
    EXPECT_FALSE(v.intact);
    EXPECT_EQ(v.first_bad_record, std::optional<std::size_t>(3)) << v.message;
  }
}

TEST_F(JournalHostile, RandomlyMutatedSessionFiles) {
  std::ostringstream out;
  write_session_jsonl(SqliteJournalReader(dir.file("good.sqlite")), out);
  const std::string text = out.str();
  Rng rng(9);
  int refused = 0;
  for (int trial = 0; trial < 160; ++trial) {
    std::string bad = text;
    switch (trial % 4) {
      case 0: bad[rng.below(bad.size())] = static_cast<char>(rng.next()); break;
      case 1: bad.resize(rng.below(bad.size())); break;
      case 2: bad.insert(rng.below(bad.size()), std::string(1 + rng.below(8), "{}[],:\"0e-\\\n"[rng.below(12)])); break;
      case 3: bad.erase(rng.below(bad.size()), 1 + rng.below(30)); break;
    }
    if (use(with_bytes(bad)) != "") ++refused;
  }
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace c3d::journal_test
