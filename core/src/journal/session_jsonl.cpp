#include "c3d/core/journal/session_jsonl.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "base64.h"
#include "c3d/core/journal/record_validation.h"
#include "journal_json.h"

namespace c3d::journal {

namespace {

using nlohmann::ordered_json;

/// Reads lines in blocks, never holding more than one bounded line.
class LineReader {
 public:
  LineReader(std::istream& in, uint64_t offset = 0, std::size_t line = 0)
      : in_(in), offset_(offset), number_(line) {}

  /// The next line without its '\n' (and a trailing '\r'); false at the end.
  bool next(std::string& line) {
    line.clear();
    start_ = offset_;
    bool any = false;
    while (true) {
      if (pos_ == end_) {
        in_.read(buf_, sizeof buf_);
        end_ = static_cast<std::size_t>(in_.gcount());
        pos_ = 0;
        if (end_ == 0) {
          if (!any) return false;
          break;
        }
      }
      any = true;
      const char* nl = static_cast<const char*>(std::memchr(buf_ + pos_, '\n', end_ - pos_));
      const std::size_t take = nl ? static_cast<std::size_t>(nl - (buf_ + pos_)) : end_ - pos_;
      append(line, buf_ + pos_, take);
      pos_ += take;
      offset_ += take;
      if (nl) {
        ++pos_;
        ++offset_;
        break;
      }
    }
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::size_t number() const { return number_; }
  uint64_t start() const { return start_; }

 private:
  void append(std::string& line, const char* p, std::size_t n) {
    const std::size_t size = line.size() + n;
    // Only a checkpoint line may be longer than kMaxSessionLineBytes; say so
    // as soon as a line passes that, without reading the rest of it.
    if (size > kMaxSessionLineBytes && line.size() <= kMaxSessionLineBytes) {
      std::string head = line;
      head.append(p, std::min<std::size_t>(n, 64));
      if (head.substr(0, 64).find("\"checkpoint\"") == std::string::npos)
        throw SessionLineError(number_ + 1, "the line is too long (more than " +
                                                std::to_string(kMaxSessionLineBytes) + " bytes)");
    }
    if (size > kMaxCheckpointLineBytes)
      throw SessionLineError(number_ + 1, "the line is too long (more than " +
                                              std::to_string(kMaxCheckpointLineBytes) + " bytes)");
    line.append(p, n);
  }

  std::istream& in_;
  char buf_[1 << 16];
  std::size_t pos_ = 0, end_ = 0;
  uint64_t offset_;
  uint64_t start_ = 0;
  std::size_t number_;
};

struct ParseState {
  bool header_seen = false;
  int64_t commands = 0;
  int64_t last_checkpoint = 0;
  std::size_t skipped = 0;
};

enum class LineKind { Blank, Header, Record, Checkpoint };

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

class LineParser {
 public:
  LineParser(std::size_t number, ParseState& state) : number_(number), state_(state) {}

  [[noreturn]] void fail(const std::string& what) const { throw SessionLineError(number_, what); }

  LineKind parse(std::string_view text, SessionHeader& header, Record& record, Checkpoint& cp) {
    if (is_blank(text)) return LineKind::Blank;
    ordered_json j;
    try {
      j = json_text::parse(text);
    } catch (const JournalError& e) {
      fail(e.what());
    }
    if (!j.is_object()) fail("expected a JSON object");
    if (!state_.header_seen) {
      parse_header(j, header);
      state_.header_seen = true;
      return LineKind::Header;
    }
    if (text.size() > kMaxSessionLineBytes && !j.contains("checkpoint"))
      fail("the line is too long (more than " + std::to_string(kMaxSessionLineBytes) + " bytes)");
    const double t = time_of(j);
    const int kinds = j.contains("sample") + j.contains("command") + j.contains("checkpoint");
    if (kinds > 1) fail("a line holds one record, but this one has more than one of \"sample\", "
                        "\"command\", \"checkpoint\"");
    if (j.contains("sample")) {
      record = parse_sample(t, j);
      return LineKind::Record;
    }
    if (j.contains("command")) {
      record = parse_command(t, j);
      return LineKind::Record;
    }
    if (j.contains("checkpoint")) {
      cp = parse_checkpoint(j);
      skip_others(j, {"t", "checkpoint"});
      return LineKind::Checkpoint;
    }
    record = parse_event(t, j);
    return LineKind::Record;
  }

 private:
  void parse_header(ordered_json& j, SessionHeader& header) const {
    if (!j.contains("format") || j["format"] != "c3d-session")
      fail("not a c3d session file: the first line must be a header "
           "{\"format\": \"c3d-session\", \"version\": 1, ...}");
    if (!j.contains("version") || !j["version"].is_number_integer())
      fail("the header has no integer \"version\"");
    const auto& v = j["version"];
    if (v.is_number_unsigned() ? v.get<uint64_t>() > static_cast<uint64_t>(kFormatVersion)
                               : v.get<int64_t>() > kFormatVersion)
      fail("this session file has version " + v.dump() + ", newer than this build of c3d reads (" +
           std::to_string(kFormatVersion) + "): use a newer c3d");
    if (v.get<int64_t>() < 1) fail("the header's version " + v.dump() + " is not a version");
    header.version = static_cast<int>(v.get<int64_t>());
    header.fields = ordered_json::object();
    for (auto& [key, value] : j.items())
      if (key != "format" && key != "version") header.fields[key] = std::move(value);
  }

  double time_of(const ordered_json& j) const {
    if (!j.contains("t")) fail("the record has no time \"t\"");
    const auto& t = j["t"];
    if (!t.is_number()) fail("the time \"t\" is not a number");
    return stored_time(t.get<double>());
  }

  void skip_others(const ordered_json& j, std::initializer_list<const char*> known) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
        ++state_.skipped;
    }
  }

  static bool get_double(const ordered_json& j, double& out) {
    if (!j.is_number()) return false;
    out = j.get<double>();
    return true;
  }

  /// A non-negative integer that fits an int64.
  bool get_count(const ordered_json& j, int64_t& out) const {
    if (j.is_number_unsigned()) {
      if (j.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)) return false;
      out = static_cast<int64_t>(j.get<uint64_t>());
      return true;
    }
    if (!j.is_number_integer() || j.get<int64_t>() < 0) return false;
    out = j.get<int64_t>();
    return true;
  }

  Record parse_sample(double t, const ordered_json& j) {
    const auto& o = j["sample"];
    if (!o.is_object()) fail("\"sample\" is not an object");
    Sample s;
    s.t = t;
    if (!o.contains("device") || !o["device"].is_string()) fail("the sample has no \"device\" name");
    s.device = o["device"].get<std::string>();
    if (!o.contains("pos") || !o["pos"].is_array() || o["pos"].size() != 3)
      fail("the sample's \"pos\" is not [x, y, z]");
    for (int k = 0; k < 3; ++k)
      if (!get_double(o["pos"][k], s.pos[k])) fail("the sample's \"pos\" holds a non-number");
    if (!o.contains("rot") || !o["rot"].is_array() || o["rot"].size() != 4)
      fail("the sample's \"rot\" is not a quaternion [w, x, y, z]");
    for (int k = 0; k < 4; ++k)
      if (!get_double(o["rot"][k], s.rot[k])) fail("the sample's \"rot\" holds a non-number");
    if (o.contains("buttons") && !get_count(o["buttons"], s.buttons))
      fail("the sample's \"buttons\" is not a non-negative integer");
    skip_others(o, {"device", "pos", "rot", "buttons"});
    skip_others(j, {"t", "sample"});
    try {
      validate_sample(s);
    } catch (const JournalError& e) {
      fail(e.what());
    }
    return s;
  }

  Record parse_command(double t, ordered_json& j) {
    CommandRecord c;
    c.t = t;
    if (!j["command"].is_object()) fail("\"command\" is not a JSON object");
    const int64_t position = state_.commands + 1;
    if (j.contains("seq")) {
      if (!get_count(j["seq"], c.seq) || c.seq < 1) fail("\"seq\" is not a positive integer");
      if (c.seq != position)
        fail("the command has seq " + std::to_string(c.seq) + " but is command " +
             std::to_string(position) + " of the file (seq counts the commands from 1)");
    }
    c.seq = position;
    if (j.contains("hash") && !j["hash"].is_null()) {
      if (!j["hash"].is_string()) fail("\"hash\" is not a string");
      c.hash = j["hash"].get<std::string>();
    }
    if (j.contains("user") && (!get_count(j["user"], c.user) || c.user > kMaxUser))
      fail("\"user\" is not a user number");
    skip_others(j, {"t", "command", "seq", "hash", "user"});
    c.command = std::move(j["command"]);
    try {
      validate_command(c);
    } catch (const JournalError& e) {
      fail(e.what());
    }
    state_.commands = position;
    return c;
  }

  Record parse_event(double t, ordered_json& j) {
    EventRecord e;
    e.t = t;
    bool found = false;
    for (auto& [key, value] : j.items()) {
      if (key == "t") continue;
      if (found) {
        ++state_.skipped;
        continue;
      }
      e.key = key;
      e.data = std::move(value);
      found = true;
    }
    if (!found) fail("the line holds no record (only \"t\")");
    try {
      validate_event(e);
    } catch (const JournalError& err) {
      fail(err.what());
    }
    return e;
  }

  Checkpoint parse_checkpoint(const ordered_json& j) {
    const auto& o = j["checkpoint"];
    if (!o.is_object()) fail("\"checkpoint\" is not an object");
    Checkpoint c;
    if (!o.contains("seq") || !get_count(o["seq"], c.seq) || c.seq < 1)
      fail("the checkpoint has no positive \"seq\"");
    if (c.seq > state_.commands)
      fail("the checkpoint of command " + std::to_string(c.seq) + " comes before that command");
    if (c.seq <= state_.last_checkpoint)
      fail("the checkpoint of command " + std::to_string(c.seq) +
           " does not come after the previous checkpoint's");
    if (!o.contains("hash") || !o["hash"].is_string()) fail("the checkpoint has no \"hash\"");
    c.hash = o["hash"].get<std::string>();
    if (!o.contains("state") || !o["state"].is_string()) fail("the checkpoint has no \"state\"");
    auto state = base64::decode(o["state"].get_ref<const std::string&>());
    if (!state) fail("the checkpoint's \"state\" is not base64");
    c.state = std::move(*state);
    skip_others(o, {"seq", "hash", "state"});
    try {
      validate_checkpoint(c);
    } catch (const JournalError& e) {
      fail(e.what());
    }
    state_.last_checkpoint = c.seq;
    return c;
  }

  std::size_t number_;
  ParseState& state_;
};

ordered_json vec_json(const double* v, int n) {
  ordered_json a = ordered_json::array();
  for (int k = 0; k < n; ++k) a.push_back(v[k]);
  return a;
}

}  // namespace

SessionJsonlStats read_session_jsonl(std::istream& in, const SessionJsonlHandler& handler) {
  SessionJsonlStats stats;
  ParseState state;
  LineReader lines(in);
  std::string line;
  SessionHeader header;
  Record record;
  Checkpoint cp;
  while (lines.next(line)) {
    LineParser p(lines.number(), state);
    switch (p.parse(line, header, record, cp)) {
      case LineKind::Blank:
        break;
      case LineKind::Header:
        if (handler.header) handler.header(header);
        break;
      case LineKind::Record:
        if (handler.record) handler.record(lines.number(), stats.records, record);
        ++stats.records;
        break;
      case LineKind::Checkpoint:
        if (handler.checkpoint) handler.checkpoint(lines.number(), cp);
        ++stats.checkpoints;
        break;
    }
  }
  stats.lines = lines.number();
  stats.skipped_keys = state.skipped;
  if (!state.header_seen) throw JournalError("the session file is empty (it has no header line)");
  return stats;
}

// ---------------------------------------------------------------------------

struct JsonlSessionReader::Impl {
  static constexpr std::size_t kStride = 1024;  // records between index points
  struct IndexPoint {
    uint64_t offset;
    std::size_t line;  // lines before it
    int64_t commands;
    int64_t last_checkpoint;
  };
  struct CheckpointEntry {
    int64_t seq;
    uint64_t offset;
    std::size_t line;
  };
  std::string path;
  SessionHeader header;
  SessionJsonlStats stats;
  std::vector<IndexPoint> index;
  std::vector<uint64_t> command_index;  // record index of each command, by seq - 1
  std::vector<CheckpointEntry> checkpoints;

  std::ifstream open() const {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw JournalError(path + ": cannot open the file");
    return f;
  }
};

JsonlSessionReader::JsonlSessionReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.path = path;
  std::ifstream f = m.open();
  ParseState state;
  LineReader lines(f);
  std::string line;
  Record record;
  Checkpoint cp;
  {
    while (lines.next(line)) {
      const ParseState before = state;
      LineParser p(lines.number(), state);
      switch (p.parse(line, m.header, record, cp)) {
        case LineKind::Blank:
        case LineKind::Header:
          break;
        case LineKind::Record:
          if (m.stats.records % Impl::kStride == 0)
            m.index.push_back({lines.start(), lines.number() - 1, before.commands,
                               before.last_checkpoint});
          if (std::holds_alternative<CommandRecord>(record)) m.command_index.push_back(m.stats.records);
          ++m.stats.records;
          break;
        case LineKind::Checkpoint:
          m.checkpoints.push_back({cp.seq, lines.start(), lines.number() - 1});
          ++m.stats.checkpoints;
          break;
      }
    }
  }
  m.stats.lines = lines.number();
  m.stats.skipped_keys = state.skipped;
  if (!state.header_seen) throw JournalError(path + ": the session file is empty (it has no header line)");
}

JsonlSessionReader::~JsonlSessionReader() = default;

SessionHeader JsonlSessionReader::header() const { return impl_->header; }
std::size_t JsonlSessionReader::record_count() const { return impl_->stats.records; }
const SessionJsonlStats& JsonlSessionReader::stats() const { return impl_->stats; }

void JsonlSessionReader::for_each(std::size_t first,
                                  const std::function<bool(std::size_t, const Record&)>& fn) const {
  const auto& m = *impl_;
  if (first >= m.stats.records) return;
  const auto& point = m.index[first / Impl::kStride];
  std::ifstream f = m.open();
  f.seekg(static_cast<std::streamoff>(point.offset));
  ParseState state;
  state.header_seen = true;
  state.commands = point.commands;
  state.last_checkpoint = point.last_checkpoint;
  LineReader lines(f, point.offset, point.line);
  std::string line;
  SessionHeader header;
  Record record;
  Checkpoint cp;
  std::size_t index = (first / Impl::kStride) * Impl::kStride;
  while (index < m.stats.records && lines.next(line)) {
    LineParser p(lines.number(), state);
    if (p.parse(line, header, record, cp) != LineKind::Record) continue;
    if (index >= first && !fn(index, record)) return;
    ++index;
  }
  if (index < m.stats.records)
    throw JournalError(m.path + ": the file changed while it was read (it ends early)");
}

std::optional<Checkpoint> JsonlSessionReader::checkpoint_at_or_before(int64_t seq) const {
  const auto& m = *impl_;
  auto it = std::upper_bound(m.checkpoints.begin(), m.checkpoints.end(), seq,
                             [](int64_t s, const Impl::CheckpointEntry& e) { return s < e.seq; });
  if (it == m.checkpoints.begin()) return std::nullopt;
  --it;
  std::ifstream f = m.open();
  f.seekg(static_cast<std::streamoff>(it->offset));
  ParseState state;
  state.header_seen = true;
  state.commands = INT64_MAX;
  LineReader lines(f, it->offset, it->line);
  std::string line;
  SessionHeader header;
  Record record;
  Checkpoint cp;
  if (!lines.next(line) || LineParser(lines.number(), state).parse(line, header, record, cp) !=
                               LineKind::Checkpoint)
    throw JournalError(m.path + ": the file changed while it was read");
  return cp;
}

std::optional<std::size_t> JsonlSessionReader::index_of_command(int64_t seq) const {
  const auto& ci = impl_->command_index;
  if (seq < 1 || static_cast<uint64_t>(seq) > ci.size()) return std::nullopt;
  return static_cast<std::size_t>(ci[static_cast<std::size_t>(seq - 1)]);
}

std::vector<int64_t> JsonlSessionReader::checkpoint_seqs() const {
  std::vector<int64_t> out;
  for (const auto& c : impl_->checkpoints) out.push_back(c.seq);
  return out;
}

// ---------------------------------------------------------------------------

std::string session_header_line(const SessionHeader& header) {
  ordered_json j{{"format", "c3d-session"}, {"version", header.version}};
  for (const auto& [key, value] : header.fields.items())
    if (key != "format" && key != "version") j[key] = value;
  return json_text::dump(j);
}

std::string session_record_line(const Record& record) {
  ordered_json j;
  if (const auto* s = std::get_if<Sample>(&record)) {
    j["t"] = s->t;
    j["sample"] = {{"device", s->device},
                   {"pos", vec_json(s->pos.data(), 3)},
                   {"rot", vec_json(s->rot.data(), 4)},
                   {"buttons", s->buttons}};
  } else if (const auto* c = std::get_if<CommandRecord>(&record)) {
    j["t"] = c->t;
    j["command"] = c->command;
    j["seq"] = c->seq;
    if (c->hash) j["hash"] = *c->hash;
    if (c->user != 0) j["user"] = c->user;
  } else {
    const auto& e = std::get<EventRecord>(record);
    j["t"] = e.t;
    j[e.key] = e.data;
  }
  return json_text::dump(j);
}

std::string session_checkpoint_line(double t, const Checkpoint& c) {
  ordered_json j;
  j["t"] = t;
  j["checkpoint"] = {{"seq", c.seq}, {"hash", c.hash}, {"state", base64::encode(c.state)}};
  return json_text::dump(j);
}

void write_session_jsonl(const JournalReader& reader, std::ostream& out,
                         const JsonlWriteOptions& options) {
  out << session_header_line(reader.header()) << '\n';
  const std::vector<int64_t> cps = options.checkpoints ? reader.checkpoint_seqs() : std::vector<int64_t>{};
  std::size_t next = 0;
  reader.for_each(0, [&](std::size_t, const Record& r) {
    out << session_record_line(r) << '\n';
    if (const auto* c = std::get_if<CommandRecord>(&r)) {
      while (next < cps.size() && cps[next] < c->seq) ++next;
      if (next < cps.size() && cps[next] == c->seq) {
        if (auto cp = reader.checkpoint_at_or_before(c->seq); cp && cp->seq == c->seq)
          out << session_checkpoint_line(c->t, *cp) << '\n';
        ++next;
      }
    }
    return static_cast<bool>(out);
  });
  out.flush();
  if (!out) throw JournalError("writing the session file failed");
}

}  // namespace c3d::journal
