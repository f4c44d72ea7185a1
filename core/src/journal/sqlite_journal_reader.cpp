#include <algorithm>
#include <filesystem>
#include <map>

#include "c3d/core/journal/record_validation.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_json.h"
#include "sqlite_db.h"
#include "sample_stream_codec.h"
#include "sqlite_sample_codec.h"
#include "sqlite_schema.h"

namespace c3d::journal {

using sqlite::Db;
using sqlite::Stmt;

bool StoredDigest::matches(const Digest& d) const {
  return length > 0 && length <= d.size() && std::equal(bytes.begin(), bytes.begin() + length, d.begin());
}

namespace {

/// Bounds on what a reader accepts from a file, whatever the file says.
constexpr int kMaxValueBytes = 128 << 20;  // one blob or text value (a checkpoint's state)
constexpr std::size_t kMaxDevices = 4096;

[[noreturn]] void corrupt(const std::string& what) {
  throw JournalError("the journal is corrupt: " + what, SQLITE_CORRUPT);
}

Digest digest_of(std::string_view blob, const std::string& what) {
  Digest d{};
  if (blob.size() != d.size()) corrupt(what + " is not a 32-byte digest");
  std::copy(blob.begin(), blob.end(), d.begin());
  return d;
}

nlohmann::ordered_json parse_json(std::string_view text, const std::string& what) {
  try {
    return json_text::parse(text);
  } catch (const JournalError& e) {
    corrupt(what + ": " + e.what());
  }
}

/// Ends a read transaction that for_each opened, also when fn throws.
class ReadSnapshot {
 public:
  explicit ReadSnapshot(Db& db) : db_(db), began_(sqlite3_get_autocommit(db.get()) != 0) {
    if (began_) db_.exec("BEGIN");
  }
  ~ReadSnapshot() {
    if (began_) {
      try {
        db_.exec("COMMIT");
      } catch (...) {
      }
    }
  }

 private:
  Db& db_;
  bool began_;
};

}  // namespace

struct SqliteJournalReader::Impl {
  std::string path;
  std::unique_ptr<Db> db;
  std::string algorithm;
  SessionHeader header;
  Digest header_digest{};
  std::map<int64_t, std::string> devices;
  std::size_t count = 0;
};

SqliteJournalReader::SqliteJournalReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw JournalError(path + ": no such file (or not a regular file)");
  m.db = std::make_unique<Db>(path, SQLITE_OPEN_READONLY);
  sqlite3_limit(m.db->get(), SQLITE_LIMIT_LENGTH, kMaxValueBytes);
  m.db->exec("PRAGMA trusted_schema = OFF");
  m.db->exec("PRAGMA cell_size_check = ON");
  sqlite::open_schema(m.db, path, false);
  Db& db = *m.db;
  try {
    {
      Stmt s(db, "SELECT value FROM meta WHERE name = 'digest'");
      if (!s.step()) corrupt("it does not say which digest its chain uses");
      m.algorithm = std::string(s.text(0, "the digest algorithm"));
      s.reset();
      if (m.algorithm != "sha-256" && m.algorithm != "hmac-sha-256")
        corrupt("its chain uses an unknown digest");
    }
    {
      Stmt s(db, "SELECT version, fields, digest FROM header WHERE id = 1");
      if (!s.step())
        throw JournalError(path + ": the journal has no session header (its recording stopped "
                                  "before it began)");
      const int64_t version = s.int64(0, "the header's version");
      if (version != kFormatVersion)
        corrupt("the session header has version " + std::to_string(version));
      m.header.version = static_cast<int>(version);
      m.header.fields = parse_json(s.text(1, "the header's fields"), "the session header");
      if (!m.header.fields.is_object()) corrupt("the session header is not a JSON object");
      m.header_digest = digest_of(s.blob(2, "the header's digest"), "the header's digest");
      s.reset();
    }
    {
      Stmt s(db, "SELECT id, name FROM devices ORDER BY id");
      while (s.step()) {
        if (m.devices.size() >= kMaxDevices) corrupt("it has too many devices");
        const int64_t id = s.int64(0, "a device id");
        const std::string name(s.text(1, "a device name"));
        if (!is_valid_device_name(name)) corrupt("a device name is not a name");
        m.devices[id] = name;
      }
    }
    {
      Stmt s(db,
             "SELECT max(coalesce((SELECT max(last_idx) FROM sample_chunks), -1), "
             "coalesce((SELECT max(idx) FROM commands), -1), "
             "coalesce((SELECT max(idx) FROM events), -1))");
      s.step();
      const int64_t last = s.int64(0, "the last record index");
      s.reset();
      if (last < -1 || last >= (int64_t{1} << 40)) corrupt("its record indices are out of range");
      m.count = static_cast<std::size_t>(last + 1);
    }
  } catch (const JournalError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw JournalError(path + ": " + what, e.code());
  }
}

SqliteJournalReader::~SqliteJournalReader() = default;

SessionHeader SqliteJournalReader::header() const { return impl_->header; }
std::size_t SqliteJournalReader::record_count() const { return impl_->count; }
std::string SqliteJournalReader::digest_algorithm() const { return impl_->algorithm; }
Digest SqliteJournalReader::header_digest() const { return impl_->header_digest; }

std::vector<std::string> SqliteJournalReader::device_names() const {
  std::vector<std::string> out;
  for (const auto& [id, name] : impl_->devices) out.push_back(name);
  return out;
}

void SqliteJournalReader::for_each(std::size_t first,
                                   const std::function<bool(std::size_t, const Record&)>& fn) const {
  for_each_stored(first, [&](std::size_t i, const Record& r, const StoredDigest&) { return fn(i, r); });
}

void SqliteJournalReader::for_each_stored(std::size_t first, const StoredRecordFn& fn) const {
  auto& m = *impl_;
  Db& db = *m.db;
  ReadSnapshot snapshot(db);
  // Statements of their own: fn may call the reader again.
  // From the start of the stream of the chunk holding `first`.
  Stmt chunks(db,
              "SELECT first_idx, last_idx, count, codec, base, data FROM sample_chunks WHERE "
              "first_idx >= coalesce((SELECT base FROM sample_chunks WHERE first_idx <= ?1 "
              "ORDER BY first_idx DESC LIMIT 1), 0) ORDER BY first_idx");
  Stmt commands(db,
                "SELECT idx, seq, t, user, command, hash, digest FROM commands WHERE idx >= ?1 "
                "ORDER BY idx");
  Stmt events(db, "SELECT idx, t, name, data, digest FROM events WHERE idx >= ?1 ORDER BY idx");
  const auto from = static_cast<int64_t>(first);
  chunks.bind(1, from);
  commands.bind(1, from);
  events.bind(1, from);

  std::vector<sqlite::ChunkSample> samples;
  sqlite::SampleStreamDecoder stream;
  std::size_t next_sample = 0;
  int64_t prev_chunk_last = -1;
  bool chunks_done = false;
  bool command_row = commands.step(), event_row = events.step();
  Record record = Sample{};
  StoredDigest stored;
  std::size_t expected = first;

  while (true) {
    // The head of each of the three sorted streams.
    while (!chunks_done && next_sample == samples.size()) {
      if (!chunks.step()) {
        chunks_done = true;
        break;
      }
      const int64_t f = chunks.int64(0, "a sample chunk's first index");
      const int64_t l = chunks.int64(1, "a sample chunk's last index");
      if (f <= prev_chunk_last) corrupt("two sample chunks overlap at record " + std::to_string(f));
      const int64_t n = chunks.int64(2, "a sample chunk's count");
      const int64_t codec = chunks.int64(3, "a sample chunk's codec");
      const int64_t base = chunks.int64(4, "a sample chunk's stream");
      const std::string_view data = chunks.blob(5, "a sample chunk");
      if (codec == sqlite::kChunkCodecV2) {
        stream.decode(data, f, l, n, base, samples);
      } else if (codec == sqlite::kChunkCodecV1 && base == f) {
        sqlite::decode_chunk(data, f, l, n, samples);
      } else {
        corrupt("the sample chunk at record " + std::to_string(f) + " has an unknown codec");
      }
      prev_chunk_last = l;
      next_sample = 0;
      while (next_sample < samples.size() && samples[next_sample].idx < first) ++next_sample;
    }
    const int64_t none = INT64_MAX;
    const int64_t si = next_sample < samples.size() ? static_cast<int64_t>(samples[next_sample].idx) : none;
    const int64_t ci = command_row ? commands.int64(0, "a command's index") : none;
    const int64_t ei = event_row ? events.int64(0, "an event's index") : none;
    const int64_t idx = std::min({si, ci, ei});
    if (idx == none) break;
    if ((idx == si) + (idx == ci) + (idx == ei) > 1) corrupt("record " + std::to_string(idx) + " is stored twice");
    if (idx != static_cast<int64_t>(expected))
      corrupt("record " + std::to_string(expected) + " is missing (the next stored record is " +
              std::to_string(idx) + ")");
    // Named only in errors (not built for every record).
    auto where = [idx] { return "record " + std::to_string(idx); };
    if (idx == si) {
      const auto& cs = samples[next_sample++];
      auto dev = m.devices.find(cs.device);
      if (dev == m.devices.end()) corrupt(where() + " names an unknown device");
      if (!std::holds_alternative<Sample>(record)) record = Sample{};
      auto& s = std::get<Sample>(record);
      s.t = cs.t;
      s.device = dev->second;
      s.pos = Vec3(cs.pose[0], cs.pose[1], cs.pose[2]);
      s.rot = {cs.pose[3], cs.pose[4], cs.pose[5], cs.pose[6]};
      s.buttons = cs.buttons;
      stored.length = sqlite::kSampleTagBytes;
      std::copy(cs.tag.begin(), cs.tag.end(), stored.bytes.begin());
    } else if (idx == ci) {
      CommandRecord c;
      c.seq = commands.int64(1, "a command's seq");
      c.t = commands.real(2, "a command's time");
      c.user = commands.int64(3, "a command's user");
      c.command = parse_json(commands.text(4, "a command"), where());
      if (!commands.is_null(5)) c.hash = std::string(commands.text(5, "a command's hash"));
      stored.bytes = digest_of(commands.blob(6, "a command's digest"), where() + "'s digest");
      stored.length = stored.bytes.size();
      record = std::move(c);
      command_row = commands.step();
    } else {
      EventRecord e;
      e.t = events.real(1, "an event's time");
      e.key = std::string(events.text(2, "an event's key"));
      e.data = parse_json(events.text(3, "an event"), where());
      stored.bytes = digest_of(events.blob(4, "an event's digest"), where() + "'s digest");
      stored.length = stored.bytes.size();
      record = std::move(e);
      event_row = events.step();
    }
    try {
      validate_record(record);
    } catch (const JournalError& e) {
      corrupt(where() + ": " + e.what());
    }
    if (!fn(expected, record, stored)) return;
    ++expected;
  }
}

std::optional<Checkpoint> SqliteJournalReader::checkpoint_at_or_before(int64_t seq) const {
  Stmt s(*impl_->db,
         "SELECT seq, state, hash FROM checkpoints WHERE seq <= ?1 ORDER BY seq DESC LIMIT 1");
  s.bind(1, seq);
  if (!s.step()) return std::nullopt;
  Checkpoint c;
  c.seq = s.int64(0, "a checkpoint's seq");
  c.state = std::string(s.blob(1, "a checkpoint's state"));
  c.hash = std::string(s.text(2, "a checkpoint's hash"));
  s.reset();
  try {
    validate_checkpoint(c, "checkpoint " + std::to_string(c.seq));
  } catch (const JournalError& e) {
    corrupt(e.what());
  }
  return c;
}

std::optional<std::size_t> SqliteJournalReader::index_of_command(int64_t seq) const {
  Stmt s(*impl_->db, "SELECT idx FROM commands WHERE seq = ?1");
  s.bind(1, seq);
  if (!s.step()) return std::nullopt;
  const int64_t idx = s.int64(0, "a command's index");
  s.reset();
  if (idx < 0) corrupt("command " + std::to_string(seq) + " has a negative index");
  return static_cast<std::size_t>(idx);
}

std::vector<int64_t> SqliteJournalReader::checkpoint_seqs() const {
  std::vector<int64_t> out;
  Stmt s(*impl_->db, "SELECT seq FROM checkpoints ORDER BY seq");
  while (s.step()) out.push_back(s.int64(0, "a checkpoint's seq"));
  return out;
}

void SqliteJournalReader::for_each_checkpoint(
    const std::function<void(const Checkpoint&, const Digest&)>& fn) const {
  Stmt s(*impl_->db, "SELECT seq, state, hash, digest FROM checkpoints ORDER BY seq");
  while (s.step()) {
    Checkpoint c;
    c.seq = s.int64(0, "a checkpoint's seq");
    c.state = std::string(s.blob(1, "a checkpoint's state"));
    c.hash = std::string(s.text(2, "a checkpoint's hash"));
    const Digest d = digest_of(s.blob(3, "a checkpoint's digest"), "a checkpoint's digest");
    fn(c, d);
  }
}

std::vector<ChainMark> SqliteJournalReader::chain_marks() const {
  std::vector<ChainMark> out;
  Stmt s(*impl_->db, "SELECT records, digest, closed FROM chain ORDER BY id");
  while (s.step()) {
    ChainMark c;
    const int64_t n = s.int64(0, "a chain link's record count");
    if (n < 0) corrupt("a chain link has a negative record count");
    c.records = static_cast<std::size_t>(n);
    c.digest = digest_of(s.blob(1, "a chain link's digest"), "a chain link's digest");
    c.closed = s.int64(2, "a chain link's closed mark") != 0;
    out.push_back(c);
  }
  return out;
}

std::string SqliteJournalReader::integrity_check() const {
  Stmt s(*impl_->db, "PRAGMA integrity_check(10)");
  std::string out;
  while (s.step()) {
    if (!out.empty()) out += "; ";
    out += s.column_type(0) == SQLITE_TEXT ? std::string(s.text(0, "integrity")) : "?";
  }
  return out;
}

std::size_t SqliteJournalReader::file_bytes() const {
  std::error_code ec;
  std::size_t n = std::filesystem::file_size(impl_->path, ec);
  if (ec) n = 0;
  const auto wal = std::filesystem::file_size(impl_->path + "-wal", ec);
  if (!ec) n += wal;
  return n;
}

}  // namespace c3d::journal
