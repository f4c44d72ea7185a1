#pragma once
// Helpers of the journal tests: a temporary directory, deterministic sessions
// (three users' hmd, pen and pip at 120 Hz, commands with undo and redo,
// events), reading a journal back into memory, and raw SQL on a journal file
// for the tamper and hostile-file tests.
#include <gtest/gtest.h>

#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/journal/journal_store.h"
#include "c3d/core/journal/records.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "c3d/core/seeded_random.h"
#include "journal/sample_stream_codec.h"

namespace c3d::journal_test {

namespace fs = std::filesystem;

/// A fresh directory, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("c3d_journal_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << bytes;
}

using Rng = c3d::SeededRandom;

/// The records of a journal, in memory.
struct SessionData {
  journal::SessionHeader header;
  std::vector<journal::Record> records;
  std::vector<journal::Checkpoint> checkpoints;
};

/// prefix + n, built step by step: GCC 12 warns falsely (-Wrestrict, bug
/// 105329) on "literal" + std::to_string(n).
inline std::string numbered(const char* prefix, int64_t n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

/// v rounded to a float. Not inlined: GCC 12.2's SLP vectorizer (-O2) was
/// seen to drop an inlined (double)(float)v pair, leaving v unrounded.
[[gnu::noinline]] inline double to_float(double v) { return static_cast<float>(v); }

/// A pose on a smooth path; `float_values` rounds every value to a float,
/// as float trackers (OpenXR, OpenVR) deliver them.
inline journal::Sample make_sample(double t, const std::string& device, int k, bool float_values) {
  auto r = [&](double v) { return float_values ? to_float(v) : v; };
  journal::Sample s;
  s.t = t;
  s.device = device;
  s.pos = Vec3(r(0.5 * k + 0.3 * std::sin(0.7 * t + k)), r(1.0 + 0.2 * std::cos(1.1 * t + k)),
               r(0.3 + 0.1 * std::sin(0.3 * t * k)));
  const double th = 0.5 * t + k;
  s.rot = {r(std::cos(th / 2)), r(0.0), r(0.6 * std::sin(th / 2)), r(0.8 * std::sin(th / 2))};
  s.buttons = (device.rfind("pen", 0) == 0 && static_cast<int>(t * 4) % 3 == 0) ? 1 : 0;
  return s;
}

/// `seconds` of a session of `users` users (hmdN, penN, pipN at 120 Hz, t an
/// integer number of nanoseconds / 1e9), a command every 0.25 s (points,
/// moves, an undo and a redo now and then) and a selection event every 1 s.
inline SessionData make_session(double seconds, int users = 3, bool float_values = true) {
  SessionData s;
  s.header.fields = {{"users", users}, {"student", "test"}, {"exercise", "journal"}};
  int64_t seq = 0;
  const int64_t ticks = static_cast<int64_t>(seconds * 120);
  for (int64_t i = 0; i < ticks; ++i) {
    for (int u = 0; u < users; ++u) {
      const char* names[] = {"hmd", "pen", "pip"};
      for (int d = 0; d < 3; ++d) {
        const int64_t ns = i * 8333333 + u * 900000 + d * 250000;
        s.records.push_back(make_sample(static_cast<double>(ns) / 1e9, numbered(names[d], u),
                                        3 * u + d, float_values));
      }
    }
    const double t = static_cast<double>(i * 8333333 + 8000000) / 1e9;
    if (i % 30 == 29) {
      journal::CommandRecord c;
      c.t = t;
      c.seq = ++seq;
      c.user = seq % users;
      if (seq % 7 == 0) c.command = {{"op", "undo"}};
      else if (seq % 7 == 1 && seq > 1) c.command = {{"op", "redo"}};
      else c.command = {{"op", "point"}, {"id", numbered("P", seq)}, {"at", {0.1 * seq, 0.5, -0.25}}};
      c.hash = std::string(64, "0123456789abcdef"[seq % 16]);
      s.records.push_back(c);
    }
    if (i % 120 == 60)
      s.records.push_back(journal::EventRecord{t, "selection", {{"user", 0}, {"ids", {"P1"}}}});
  }
  return s;
}

/// Everything `r` holds, read back.
inline SessionData read_all(const journal::JournalReader& r) {
  SessionData s;
  s.header = r.header();
  r.for_each(0, [&](std::size_t, const journal::Record& x) {
    s.records.push_back(x);
    return true;
  });
  for (int64_t seq : r.checkpoint_seqs()) s.checkpoints.push_back(*r.checkpoint_at_or_before(seq));
  return s;
}

inline uint64_t bits(double d) {
  uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}

/// Bit-exact equality of two records, with a readable failure.
inline ::testing::AssertionResult same_record(const journal::Record& a, const journal::Record& b) {
  if (a.index() != b.index()) return ::testing::AssertionFailure() << "different kinds";
  if (const auto* x = std::get_if<journal::Sample>(&a)) {
    const auto& y = std::get<journal::Sample>(b);
    bool eq = bits(x->t) == bits(y.t) && x->device == y.device && x->buttons == y.buttons;
    for (int k = 0; k < 3; ++k) eq = eq && bits(x->pos[k]) == bits(y.pos[k]);
    for (int k = 0; k < 4; ++k) eq = eq && bits(x->rot[k]) == bits(y.rot[k]);
    if (!eq) return ::testing::AssertionFailure() << "samples differ at t=" << x->t << " " << x->device;
  } else if (const auto* x = std::get_if<journal::CommandRecord>(&a)) {
    const auto& y = std::get<journal::CommandRecord>(b);
    if (bits(x->t) != bits(y.t) || x->seq != y.seq || x->user != y.user ||
        x->command.dump() != y.command.dump() || x->hash != y.hash)
      return ::testing::AssertionFailure() << "commands differ: " << x->command.dump() << " vs "
                                           << y.command.dump();
  } else {
    const auto& x2 = std::get<journal::EventRecord>(a);
    const auto& y = std::get<journal::EventRecord>(b);
    if (bits(x2.t) != bits(y.t) || x2.key != y.key || x2.data.dump() != y.data.dump())
      return ::testing::AssertionFailure() << "events differ: " << x2.key << " vs " << y.key;
  }
  return ::testing::AssertionSuccess();
}

/// Writes `s` into a new SQLite journal at `path`, flushing every `batch`.
inline void write_sqlite(const std::string& path, const SessionData& s, std::size_t batch = 500,
                         journal::SqliteJournalOptions options = {}) {
  journal::SqliteJournalWriter w(path, options);
  w.write_header(s.header);
  std::size_t n = 0, next_cp = 0;
  for (const auto& r : s.records) {
    w.append(r);
    if (const auto* c = std::get_if<journal::CommandRecord>(&r))
      while (next_cp < s.checkpoints.size() && s.checkpoints[next_cp].seq == c->seq)
        w.append_checkpoint(s.checkpoints[next_cp++]);
    if (++n % batch == 0) w.flush();
  }
  w.close();
}

/// Raw SQL on a journal file (the tests' stand-in for someone editing it).
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK)
      throw std::runtime_error("cannot open " + path);
    exec("PRAGMA synchronous = OFF");  // tests need no durability
  }
  ~RawDb() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string e = err ? err : "?";
      sqlite3_free(err);
      throw std::runtime_error(sql + ": " + e);
    }
  }
  /// Rows of a query, each column as text (blobs as raw bytes).
  std::vector<std::vector<std::string>> query(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
    std::vector<std::vector<std::string>> rows;
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const void* p = sqlite3_column_blob(s, c);
        row.emplace_back(static_cast<const char*>(p ? p : ""),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, c)));
      }
      rows.push_back(std::move(row));
    }
    sqlite3_finalize(s);
    return rows;
  }
  /// UPDATE/INSERT with one blob parameter ?1.
  void exec_blob(const std::string& sql, const std::string& blob) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
    sqlite3_bind_blob(s, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    const int rc = sqlite3_step(s);
    sqlite3_finalize(s);
    if (rc != SQLITE_DONE) throw std::runtime_error(sql + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* get() { return db_; }

 private:
  sqlite3* db_ = nullptr;
};


/// A row of `sample_chunks`, decoded (schema version 2: chunks in streams).
struct StoredChunk {
  int64_t first = 0, last = 0, base = 0;
  std::vector<journal::sqlite::ChunkSample> samples;
};

/// Every sample chunk of the file, in order, decoded the way the reader does.
inline std::vector<StoredChunk> load_chunks(RawDb& db) {
  std::vector<StoredChunk> out;
  journal::sqlite::SampleStreamDecoder decoder;
  for (const auto& row :
       db.query("SELECT first_idx, last_idx, count, base, data FROM sample_chunks ORDER BY first_idx")) {
    StoredChunk c;
    c.first = std::stoll(row[0]);
    c.last = std::stoll(row[1]);
    c.base = std::stoll(row[3]);
    decoder.decode(row[4], c.first, c.last, std::stoll(row[2]), c.base, c.samples);
    out.push_back(std::move(c));
  }
  return out;
}

/// Replaces every sample chunk with `chunks`, encoded the way the writer
/// does (each chunk a key chunk where it was one; empty chunks left out):
/// what someone who read docs/journal.md could do to a file.
inline void store_chunks(RawDb& db, const std::vector<StoredChunk>& chunks) {
  db.exec("BEGIN");
  db.exec("DELETE FROM sample_chunks");
  journal::sqlite::SampleStreamEncoder e;
  for (const auto& c : chunks) {
    if (c.samples.empty()) continue;
    e.next_chunk(c.base == c.first || c.base == static_cast<int64_t>(c.samples[0].idx));
    for (const auto& s : c.samples) {
      journal::Sample x;
      x.t = s.t;
      x.pos = Vec3(s.pose[0], s.pose[1], s.pose[2]);
      x.rot = {s.pose[3], s.pose[4], s.pose[5], s.pose[6]};
      x.buttons = s.buttons;
      e.add(s.idx, s.device, x, s.tag.data());
    }
    const std::string& data = e.finish();
    db.exec_blob("INSERT INTO sample_chunks VALUES (" + std::to_string(e.first_idx()) + ", " +
                     std::to_string(e.last_idx()) + ", " + std::to_string(e.count()) + ", 2, " +
                     std::to_string(e.base()) + ", ?1)",
                 data);
  }
  db.exec("COMMIT");
}

}  // namespace c3d::journal_test
