// The JSON Lines interchange: what session.md allows reads, what it does not
// is refused with the line's number, and JSON Lines <-> SQLite round trips
// are byte-identical.
#include <gtest/gtest.h>

#include <sstream>

#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_test_support.h"

namespace c3d::journal_test {
namespace {

using namespace c3d::journal;

const char* kHeader = R"({"format":"c3d-session","version":1,"student":"ana"})";

SessionData parse(const std::string& text, SessionJsonlStats* stats = nullptr) {
  std::istringstream in(text);
  SessionData s;
  const auto st = read_session_jsonl(
      in, {[&](const SessionHeader& h) { s.header = h; },
           [&](std::size_t, std::size_t, const Record& r) { s.records.push_back(r); },
           [&](std::size_t, const Checkpoint& c) { s.checkpoints.push_back(c); }});
  if (stats) *stats = st;
  return s;
}

/// The line number and message of the error `text` gives.
std::pair<std::size_t, std::string> error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SessionLineError& e) {
    return {e.line(), e.what()};
  } catch (const JournalError& e) {
    return {0, e.what()};
  }
  return {0, "no error"};
}

std::string export_text(const JournalReader& r) {
  std::ostringstream out;
  write_session_jsonl(r, out);
  return out.str();
}

TEST(JournalJsonl, ReadsTheRecordsOfSessionMd) {
  const std::string text = std::string(kHeader) + "\n" +
      R"({"t": 1.25, "sample": {"device": "pen0", "pos": [0.1, 0.2, 0.3], "rot": [1, 0, 0, 0], "buttons": 1}}
{"t": 1.27, "command": {"op": "point", "id": "A", "at": [0, 0, 0]}, "seq": 1, "hash": "ab12"}

{"t": 1.30, "command": {"op": "undo"}}
{"t": 1.31, "selection": {"user": 0, "ids": ["A"]}, "later": 1}
{"t": 1.32, "command": {"op": "redo"}, "seq": 3, "user": 2, "extra": true}
)";
  SessionJsonlStats stats;
  const SessionData s = parse(text, &stats);
  EXPECT_EQ(s.header.fields.dump(), R"({"student":"ana"})");
  ASSERT_EQ(s.records.size(), 5u);
  const auto& sample = std::get<Sample>(s.records[0]);
  EXPECT_EQ(sample.device, "pen0");
  EXPECT_EQ(sample.pos.y(), 0.2);
  EXPECT_EQ(sample.buttons, 1);
  const auto& a = std::get<CommandRecord>(s.records[1]);
  EXPECT_EQ(a.seq, 1);
  EXPECT_EQ(a.hash, "ab12");
  const auto& undo = std::get<CommandRecord>(s.records[2]);
  EXPECT_EQ(undo.seq, 2);  // left out: its position
  EXPECT_FALSE(undo.hash.has_value());
  const auto& sel = std::get<EventRecord>(s.records[3]);
  EXPECT_EQ(sel.key, "selection");
  EXPECT_EQ(sel.data.dump(), R"({"user":0,"ids":["A"]})");
  EXPECT_EQ(std::get<CommandRecord>(s.records[4]).user, 2);
  EXPECT_EQ(stats.skipped_keys, 2u);  // "later" and "extra"
  EXPECT_EQ(stats.lines, 7u);
}

TEST(JournalJsonl, RefusesBadLinesNamingThem) {
  const std::string h = std::string(kHeader) + "\n";
  const std::string ok = R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[1,0,0,0]}})" "\n";
  struct Case {
    std::string text;
    std::size_t line;
    const char* says;
  } cases[] = {
      {"", 0, "empty"},
      {"\n\n", 0, "empty"},
      {R"({"format":"other","version":1})", 1, "not a c3d session"},
      {R"({"format":"c3d-session"})", 1, "version"},
      {R"({"format":"c3d-session","version":2})", 1, "newer than this build"},
      {R"({"format":"c3d-session","version":0})", 1, "not a version"},
      {h + ok + "not json\n", 3, "malformed JSON"},
      {h + "[1,2]\n", 2, "JSON object"},
      {h + R"({"sample":{"device":"pen0","pos":[0,0,0],"rot":[1,0,0,0]}})", 2, "no time"},
      {h + R"({"t":"1","selection":1})", 2, "not a number"},
      {h + R"({"t":1e400,"selection":1})", 2, "out of range"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0],"rot":[1,0,0,0]}})", 2, "pos"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,1e999,0],"rot":[1,0,0,0]}})", 2, "range"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[1,0,0]}})", 2, "rot"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[2,0,0,0]}})", 2, "unit quaternion"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[0,0,0,0]}})", 2, "unit quaternion"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[1,0,0,0],"buttons":-1}})", 2, "buttons"},
      {h + R"({"t":1,"sample":{"device":"pen0","pos":[0,0,0],"rot":[1,0,0,0],"buttons":1.5}})", 2, "buttons"},
      {h + R"({"t":1,"sample":{"device":"x'; DROP TABLE samples;--","pos":[0,0,0],"rot":[1,0,0,0]}})", 2, "not a name"},
      {h + R"({"t":1,"command":{"op":"undo"},"seq":2})", 2, "seq 2 but is command 1"},
      {h + R"({"t":1,"command":{"op":"undo"},"seq":0})", 2, "positive"},
      {h + R"({"t":1,"command":"undo"})", 2, "not a JSON object"},
      {h + R"({"t":1,"command":{"op":"undo"},"hash":"; DROP"})", 2, "not a hash"},
      {h + R"({"t":1,"command":{"op":"undo"},"user":-3})", 2, "user"},
      {h + R"({"t":1,"command":{"op":"undo"},"sample":{}})", 2, "more than one"},
      {h + R"({"t":1})", 2, "no record"},
      {h + R"({"t":1,"bad key!":1})", 2, "not a key"},
      {h + R"({"t":1,"checkpoint":{"seq":1,"hash":"aa","state":""}})", 2, "before that command"},
      {h + R"({"t":1,"command":{"op":"undo"}})" "\n" R"({"t":1,"checkpoint":{"seq":1,"hash":"aa","state":"@@@@"}})", 3, "base64"},
      {h + ok + "\xff\xfe\n", 3, "UTF-8"},
      {h + std::string(20, '[') + std::string(20, ']') + "\n", 2, "nested too deeply"},
  };
  for (const auto& c : cases) {
    const auto [line, what] = error_of(c.text);
    EXPECT_EQ(line, c.line) << c.text.substr(0, 200) << "\n -> " << what;
    EXPECT_NE(what.find(c.says), std::string::npos) << c.text.substr(0, 200) << "\n -> " << what;
  }
}

TEST(JournalJsonl, RefusesAnEnormousLineWithoutReadingItAll) {
  // 200 MiB of one line would exhaust a reader that buffers whole lines.
  struct Endless : std::streambuf {
    std::size_t served = 0;
    char buf[4096];
    int_type underflow() override {
      if (served == 0) {
        std::string h = std::string(kHeader) + "\n{\"t\":1,\"x\":\"";
        std::copy(h.begin(), h.end(), buf);
        setg(buf, buf, buf + h.size());
      } else {
        std::fill(buf, buf + sizeof buf, 'a');
        setg(buf, buf, buf + sizeof buf);
      }
      served += static_cast<std::size_t>(egptr() - eback());
      return served > (std::size_t{200} << 20) ? traits_type::eof() : buf[0];
    }
  } source;
  std::istream in(&source);
  try {
    read_session_jsonl(in, {});
    FAIL() << "no error";
  } catch (const SessionLineError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("too long"), std::string::npos);
  }
  EXPECT_LT(source.served, std::size_t{2} << 20);
}

TEST(JournalJsonl, RefusesTooManyValuesInALine) {
  std::string line = R"({"t":1,"x":[)";
  for (int i = 0; i < 200000; ++i) line += "0,";
  line += "0]}";
  const auto [n, what] = error_of(std::string(kHeader) + "\n" + line);
  EXPECT_EQ(n, 2u);
  EXPECT_NE(what.find("too many values"), std::string::npos) << what;
}

TEST(JournalJsonl, ExportImportExportIsByteIdentical) {
  TempDir dir;
  SessionData s = make_session(2.0, 3, /*float_values=*/false);
  s.checkpoints.push_back({2, std::string("\0\1\2state", 8), std::string(64, 'e')});
  s.checkpoints.push_back({5, "", std::string(64, 'f')});
  write_sqlite(dir.file("a.sqlite"), s, 333);
  const std::string first = export_text(SqliteJournalReader(dir.file("a.sqlite")));
  write_file(dir.file("a.jsonl"), first);
  {
    JsonlSessionReader jr(dir.file("a.jsonl"));
    SqliteJournalWriter w(dir.file("b.sqlite"));
    copy_journal(jr, w);
  }
  const std::string second = export_text(SqliteJournalReader(dir.file("b.sqlite")));
  EXPECT_EQ(first, second);
  // And the JSON Lines reader exports the same text too.
  EXPECT_EQ(export_text(JsonlSessionReader(dir.file("a.jsonl"))), first);
  // The records survive bit for bit.
  const SessionData back = read_all(SqliteJournalReader(dir.file("b.sqlite")));
  ASSERT_EQ(back.records.size(), s.records.size());
  for (std::size_t i = 0; i < s.records.size(); ++i)
    ASSERT_TRUE(same_record(back.records[i], s.records[i])) << "record " << i;
  ASSERT_EQ(back.checkpoints.size(), 2u);
  EXPECT_EQ(back.checkpoints[0].state, s.checkpoints[0].state);
}

TEST(JournalJsonl, HandWrittenFilesRoundTripAfterTheFirstExport) {
  TempDir dir;
  // Integers for doubles, spaces, left-out seq and buttons, CRLF line ends.
  write_file(dir.file("hand.jsonl"),
             std::string(R"({ "format": "c3d-session", "version": 1, "users": [0, 1] })") + "\r\n" +
                 R"({"t": 0, "sample": {"device": "hmd1", "pos": [0, 1.7, 0], "rot": [1, 0, 0, 0]}})" "\r\n" +
                 R"({"t": 0.5, "command": {"op": "point", "id": "'; DROP TABLE commands; --", "at": [1, 2, 3]}})" "\r\n" +
                 R"({"t": 0.75, "menu": {"open": "curves"}})" "\r\n");
  auto a = open_journal_reader(dir.file("hand.jsonl"));
  const std::string first = export_text(*a);
  {
    SqliteJournalWriter w(dir.file("hand.sqlite"));
    copy_journal(*a, w);
  }
  EXPECT_EQ(export_text(SqliteJournalReader(dir.file("hand.sqlite"))), first);
  EXPECT_NE(first.find(R"("id":"'; DROP TABLE commands; --")"), std::string::npos);
  RawDb raw(dir.file("hand.sqlite"));
  EXPECT_EQ(raw.query("SELECT count(*) FROM commands")[0][0], "1");
}

TEST(JournalJsonl, ReaderSeeksAnywhere) {
  TempDir dir;
  const SessionData s = make_session(4.0, 3);
  write_sqlite(dir.file("a.sqlite"), s);
  write_file(dir.file("a.jsonl"), export_text(SqliteJournalReader(dir.file("a.sqlite"))));
  JsonlSessionReader r(dir.file("a.jsonl"));
  ASSERT_EQ(r.record_count(), s.records.size());
  for (std::size_t first : {std::size_t{0}, std::size_t{1023}, std::size_t{1024}, std::size_t{2500},
                            s.records.size() - 1}) {
    std::size_t n = 0;
    r.for_each(first, [&](std::size_t i, const Record& x) {
      EXPECT_EQ(i, first + n);
      EXPECT_TRUE(same_record(x, s.records[i])) << i;
      return ++n < 10;
    });
    EXPECT_GT(n, 0u);
  }
  int64_t seq = 0;
  for (std::size_t i = 0; i < s.records.size(); ++i) {
    if (std::holds_alternative<CommandRecord>(s.records[i])) {
      EXPECT_EQ(r.index_of_command(++seq), i);
    }
  }
  EXPECT_FALSE(r.index_of_command(seq + 1).has_value());
}

TEST(JournalJsonl, OpensByContentNotByName) {
  TempDir dir;
  write_sqlite(dir.file("journal.jsonl"), make_session(0.2));  // a SQLite file, oddly named
  write_file(dir.file("session.sqlite"), std::string(kHeader) + "\n");
  EXPECT_NE(dynamic_cast<SqliteJournalReader*>(open_journal_reader(dir.file("journal.jsonl")).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<JsonlSessionReader*>(open_journal_reader(dir.file("session.sqlite")).get()),
            nullptr);
  EXPECT_THROW(open_journal_reader(dir.file("missing")), JournalError);
}

}  // namespace
}  // namespace c3d::journal_test
