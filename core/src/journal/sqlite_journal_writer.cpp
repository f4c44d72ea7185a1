#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/record_validation.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "journal_json.h"
#include "sqlite_db.h"
#include "sample_stream_codec.h"
#include "sqlite_schema.h"

namespace c3d::journal {

namespace {

/// Rollback-journal mode needs the file to itself: while a reader (a live
/// grading, an export) has it open, the switch is retried for up to two
/// seconds; after that the journal stays in WAL mode, closed and complete
/// (its WAL merged by the checkpoint before), which every reader takes.
void leave_wal_mode(sqlite::Db& db) {
  for (int attempt = 0;; ++attempt) {
    try {
      db.exec("PRAGMA journal_mode = DELETE");
      return;
    } catch (const JournalError& e) {
      if ((e.code() & 0xff) != SQLITE_BUSY && (e.code() & 0xff) != SQLITE_LOCKED) throw;
      if (attempt == 40) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

using sqlite::Db;
using sqlite::Stmt;

/// A commit writes a link of the chain (a full digest) once this many records
/// have come since the last one; close() writes the last.
constexpr std::size_t kRecordsPerMark = 256;

struct SqliteJournalWriter::Impl {
  std::string path;
  SqliteJournalOptions options;
  DigestChain chain;
  std::unique_ptr<Db> db;
  std::unique_ptr<Stmt> ins_header, ins_device, ins_chunk, ins_command, ins_event, ins_checkpoint,
      sel_command_digest, ins_chain;
  std::vector<std::pair<std::string, int64_t>> devices;
  sqlite::SampleStreamEncoder chunk;
  Digest last{};
  std::size_t records = 0;
  std::size_t marked = 0;  // records covered by the last chain link
  int64_t commands = 0;
  bool header_written = false, in_tx = false, dirty = false, closed = false;
  std::string failure;  // set once a write failed: the writer refuses everything after
  std::string bytes;    // canonical bytes, reused

  Impl(const std::string& p, SqliteJournalOptions o)
      : path(p), options(std::move(o)), chain(options.key) {}

  void check_usable() const {
    if (closed) throw JournalError(path + ": the journal is closed");
    if (!failure.empty()) throw JournalError(path + ": an earlier write failed: " + failure);
  }
  void begin() {
    if (!in_tx) {
      db->exec("BEGIN IMMEDIATE");
      in_tx = true;
    }
  }
  /// Runs `f`; a JournalError from SQLite makes the writer unusable (its
  /// transaction is rolled back at close), a validation error does not.
  template <class F>
  void guarded(F&& f) {
    check_usable();
    try {
      f();
    } catch (const JournalError& e) {
      if (e.code() != 0) failure = e.what();
      throw;
    }
  }
  int64_t device_id(const std::string& name) {
    for (const auto& [n, id] : devices)
      if (n == name) return id;
    const int64_t id = static_cast<int64_t>(devices.size()) + 1;
    if (id > sqlite::kMaxStreamDevices)
      throw JournalError("a journal holds at most " + std::to_string(sqlite::kMaxStreamDevices) +
                         " devices; '" + name + "' would be one more");
    begin();
    ins_device->bind(1, id).bind_text(2, name).run();
    devices.emplace_back(name, id);
    return id;
  }
  void write_chunk() {
    if (chunk.empty()) return;
    begin();
    const auto& d = chunk.finish();
    ins_chunk->bind(1, static_cast<int64_t>(chunk.first_idx()))
        .bind(2, static_cast<int64_t>(chunk.last_idx()))
        .bind(3, chunk.count())
        .bind(4, sqlite::kChunkCodecV2)
        .bind(5, static_cast<int64_t>(chunk.base()))
        .bind_blob(6, d.data(), d.size())
        .run();
    // A chunk continues the stream of the one before until the stream holds
    // kKeyChunkSamples: a reader decodes at most that many to reach a record.
    chunk.next_chunk(chunk.since_key() >= sqlite::kKeyChunkSamples);
  }
  void mark(bool closing) {
    begin();
    marked = records;
    ins_chain->bind(1, static_cast<int64_t>(records))
        .bind_blob(2, last.data(), last.size())
        .bind(3, int64_t{closing ? 1 : 0})
        .run();
  }
  void prepare() {
    const Db& d = *db;
    ins_header = std::make_unique<Stmt>(
        d, "INSERT INTO header (id, version, fields, digest) VALUES (1, ?1, ?2, ?3)");
    ins_device = std::make_unique<Stmt>(d, "INSERT INTO devices (id, name) VALUES (?1, ?2)");
    ins_chunk = std::make_unique<Stmt>(
        d,
        "INSERT INTO sample_chunks (first_idx, last_idx, count, codec, base, data) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    ins_command = std::make_unique<Stmt>(
        d,
        "INSERT INTO commands (idx, seq, t, user, command, hash, digest) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    ins_event = std::make_unique<Stmt>(
        d, "INSERT INTO events (idx, t, name, data, digest) VALUES (?1, ?2, ?3, ?4, ?5)");
    ins_checkpoint = std::make_unique<Stmt>(
        d, "INSERT INTO checkpoints (seq, state, hash, digest) VALUES (?1, ?2, ?3, ?4)");
    sel_command_digest = std::make_unique<Stmt>(d, "SELECT digest FROM commands WHERE seq = ?1");
    ins_chain = std::make_unique<Stmt>(
        d, "INSERT INTO chain (records, digest, closed) VALUES (?1, ?2, ?3)");
  }
  void commit() {
    write_chunk();
    if (dirty && records - marked >= kRecordsPerMark) mark(false);
    dirty = false;
    if (in_tx) {
      db->exec("COMMIT");
      in_tx = false;
    }
  }
};

SqliteJournalWriter::SqliteJournalWriter(const std::string& path, SqliteJournalOptions options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-journal"})
    if (fs::exists(path + suffix, ec))
      throw JournalError(path + suffix + " already exists; a journal is never overwritten");
  if (options.max_chunk_samples < 1 ||
      options.max_chunk_samples > static_cast<std::size_t>(sqlite::kMaxChunkSamples))
    throw JournalError("max_chunk_samples must be between 1 and 65536");
  impl_ = std::make_unique<Impl>(path, std::move(options));
  auto& m = *impl_;
  m.db = std::make_unique<Db>(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  // 16 KiB pages: a live commit's sample chunk (about 900 bytes) leaves 20 %
  // of a 4 KiB page unused, 3 % of a 16 KiB one.
  m.db->exec("PRAGMA page_size = 16384");
  m.db->exec("PRAGMA journal_mode = WAL");
  m.db->exec("PRAGMA synchronous = NORMAL");
  sqlite::create_schema(*m.db, m.chain.algorithm());
  m.prepare();
}

SqliteJournalWriter::SqliteJournalWriter(ResumeTag, const std::string& path,
                                         SqliteJournalOptions options) {
  if (!std::filesystem::exists(path)) throw JournalError(path + ": no journal to resume");
  if (options.max_chunk_samples < 1 ||
      options.max_chunk_samples > static_cast<std::size_t>(sqlite::kMaxChunkSamples))
    throw JournalError("max_chunk_samples must be between 1 and 65536");
  impl_ = std::make_unique<Impl>(path, std::move(options));
  auto& m = *impl_;
  // The writable connection first: it recovers the WAL of a killed writer and
  // migrates an older schema in place, before anything is read.
  m.db = std::make_unique<Db>(path, SQLITE_OPEN_READWRITE);
  sqlite::open_schema(m.db, path, true);
  m.db->exec("PRAGMA journal_mode = WAL");
  m.db->exec("PRAGMA synchronous = NORMAL");

  const SqliteJournalReader reader(path);
  const VerifyReport report = verify_journal(reader, VerifyOptions{m.options.key});
  if (!report.intact)
    throw JournalError(path + ": cannot resume a journal that does not verify: " + report.message);
  m.header_written = true;
  m.last = m.chain.of_header(reader.header());
  double last_t = 0;
  reader.for_each(0, [&](std::size_t, const Record& r) {
    m.bytes.clear();
    append_canonical(m.bytes, r);
    m.last = m.chain.next(m.last, m.bytes);
    if (std::holds_alternative<CommandRecord>(r)) ++m.commands;
    last_t = time_of(r);
    ++m.records;
    return true;
  });
  const auto names = reader.device_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    m.devices.emplace_back(names[i], static_cast<int64_t>(i) + 1);
  const auto marks = reader.chain_marks();
  m.marked = marks.empty() ? 0 : marks.back().records;
  resume_.records = m.records;
  resume_.commands = m.commands;
  resume_.last_t = last_t;
  resume_.was_closed = report.closed;
  m.prepare();
  // Marks the seam, so that the verifier accepts records after a closing link.
  append(EventRecord{last_t, kResumedEventKey,
                     {{"records", m.records}, {"closed", report.closed}}});
  flush();
}

std::unique_ptr<SqliteJournalWriter> SqliteJournalWriter::resume(const std::string& path,
                                                                 SqliteJournalOptions options) {
  return std::unique_ptr<SqliteJournalWriter>(
      new SqliteJournalWriter(ResumeTag{}, path, std::move(options)));
}

SqliteJournalWriter::~SqliteJournalWriter() {
  try {
    close();
  } catch (...) {
  }
}

void SqliteJournalWriter::write_header(const SessionHeader& header) {
  auto& m = *impl_;
  m.guarded([&] {
    if (m.header_written) throw JournalError(m.path + ": the header is already written");
    if (!header.fields.is_object()) throw JournalError("the session header is not a JSON object");
    if (header.fields.contains("format") || header.fields.contains("version"))
      throw JournalError("the header fields must not hold \"format\" or \"version\"");
    const std::string fields = json_text::dump(header.fields);
    if (fields.size() > kMaxPayloadBytes) throw JournalError("the session header is too large");
    m.last = m.chain.of_header(header);
    m.begin();
    m.ins_header->bind(1, int64_t{header.version})
        .bind_text(2, fields)
        .bind_blob(3, m.last.data(), m.last.size())
        .run();
    m.db->exec("COMMIT");
    m.in_tx = false;
    m.header_written = true;
  });
}

void SqliteJournalWriter::append(const Record& record) {
  auto& m = *impl_;
  m.guarded([&] {
    if (!m.header_written) throw JournalError(m.path + ": append before the header");
    const std::string where = "record " + std::to_string(m.records);
    if (const auto* s = std::get_if<Sample>(&record)) {
      validate_sample(*s, where);
      Sample copy;
      const Sample* sp = s;
      if (std::signbit(s->t) && s->t == 0) {
        copy = *s;
        copy.t = 0.0;
        sp = &copy;
      }
      m.bytes.clear();
      append_canonical(m.bytes, *sp);
      const Digest d = m.chain.next(m.last, m.bytes);
      const int64_t id = m.device_id(sp->device);
      m.begin();
      m.chunk.add(m.records, id, *sp, d.data());
      m.last = d;
      ++m.records;
      m.dirty = true;
      if (m.chunk.count() >= static_cast<int64_t>(m.options.max_chunk_samples)) m.write_chunk();
    } else if (const auto* c = std::get_if<CommandRecord>(&record)) {
      validate_command(*c, where);
      const int64_t seq = c->seq == 0 ? m.commands + 1 : c->seq;
      if (seq != m.commands + 1)
        throw JournalError(where + ": the command has seq " + std::to_string(seq) +
                           " but is command " + std::to_string(m.commands + 1) +
                           " (seq counts the commands from 1)");
      const std::string json = json_text::dump(c->command);
      if (json.size() > kMaxPayloadBytes) throw JournalError(where + ": the command is too large");
      const double t = stored_time(c->t);
      m.bytes.clear();
      append_canonical_command(m.bytes, t, seq, c->user, json, c->hash);
      const Digest d = m.chain.next(m.last, m.bytes);
      m.begin();
      m.ins_command->bind(1, static_cast<int64_t>(m.records)).bind(2, seq).bind(3, t).bind(4, c->user);
      m.ins_command->bind_text(5, json);
      if (c->hash) m.ins_command->bind_text(6, *c->hash);
      else m.ins_command->bind_null(6);
      m.ins_command->bind_blob(7, d.data(), d.size()).run();
      m.last = d;
      ++m.records;
      ++m.commands;
      m.dirty = true;
    } else {
      const auto& e = std::get<EventRecord>(record);
      validate_event(e, where);
      const std::string json = json_text::dump(e.data);
      if (json.size() > kMaxPayloadBytes) throw JournalError(where + ": the record is too large");
      const double t = stored_time(e.t);
      m.bytes.clear();
      append_canonical_event(m.bytes, t, e.key, json);
      const Digest d = m.chain.next(m.last, m.bytes);
      m.begin();
      m.ins_event->bind(1, static_cast<int64_t>(m.records))
          .bind(2, t)
          .bind_text(3, e.key)
          .bind_text(4, json)
          .bind_blob(5, d.data(), d.size())
          .run();
      m.last = d;
      ++m.records;
      m.dirty = true;
    }
  });
}

void SqliteJournalWriter::append_checkpoint(const Checkpoint& checkpoint) {
  auto& m = *impl_;
  m.guarded([&] {
    validate_checkpoint(checkpoint, "checkpoint " + std::to_string(checkpoint.seq));
    if (checkpoint.seq > m.commands)
      throw JournalError("checkpoint " + std::to_string(checkpoint.seq) +
                         ": there is no such command yet");
    m.begin();
    Digest base{};
    m.sel_command_digest->bind(1, checkpoint.seq);
    if (!m.sel_command_digest->step())
      throw JournalError("checkpoint " + std::to_string(checkpoint.seq) + ": no such command");
    const auto blob = m.sel_command_digest->blob(0, "a command's digest");
    if (blob.size() == base.size()) std::copy(blob.begin(), blob.end(), base.begin());
    m.sel_command_digest->reset();
    m.bytes.clear();
    append_canonical(m.bytes, checkpoint);
    const Digest d = m.chain.next(base, m.bytes);
    try {
      m.ins_checkpoint->bind(1, checkpoint.seq)
          .bind_blob(2, checkpoint.state.data(), checkpoint.state.size())
          .bind_text(3, checkpoint.hash)
          .bind_blob(4, d.data(), d.size())
          .run();
    } catch (const JournalError& e) {
      if ((e.code() & 0xFF) == SQLITE_CONSTRAINT)
        throw JournalError("checkpoint " + std::to_string(checkpoint.seq) + " is already stored");
      throw;
    }
  });
}

void SqliteJournalWriter::flush() {
  auto& m = *impl_;
  m.guarded([&] { m.commit(); });
}

void SqliteJournalWriter::close() {
  if (!impl_ || impl_->closed) return;
  auto& m = *impl_;
  const bool ok = m.failure.empty() && m.header_written;
  m.closed = true;
  if (ok) {
    m.commit();
    m.mark(true);
    m.db->exec("COMMIT");
    m.in_tx = false;
  }
  m.ins_header.reset(), m.ins_device.reset(), m.ins_chunk.reset(), m.ins_command.reset();
  m.ins_event.reset(), m.ins_checkpoint.reset(), m.sel_command_digest.reset(), m.ins_chain.reset();
  if (m.in_tx) {
    try {
      m.db->exec("ROLLBACK");
    } catch (...) {
    }
  }
  if (ok) {
    // One self-contained file: the WAL merged, rollback-journal mode.
    m.db->exec("PRAGMA wal_checkpoint(TRUNCATE)");
    leave_wal_mode(*m.db);
  }
  m.db->close();
}

std::size_t SqliteJournalWriter::record_count() const { return impl_->records; }
int64_t SqliteJournalWriter::command_count() const { return impl_->commands; }

}  // namespace c3d::journal
