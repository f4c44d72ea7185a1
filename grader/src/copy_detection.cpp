#include "c3d/grader/copy_detection.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/record_digest.h"
#include "c3d/grader/grading.h"

namespace c3d::grader {

namespace {

/// FNV-1a, 64 bits: the same hashes on every machine and run, so findings
/// and their order never depend on the standard library.
class Fnv {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
  }
  void u64(uint64_t v) { bytes(&v, sizeof v); }
  void real(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void text(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ULL;
};

bool same_pose(const journal::Sample& a, const journal::Sample& b) {
  return a.pos == b.pos && a.rot == b.rot;
}

/// A window's hash: the device, every sample's pose bits and buttons, and
/// the gaps between their times to the microsecond. The times themselves are
/// left out, so a copy whose clock was shifted has the same windows (the
/// gaps of shifted times differ from the original's by rounding only).
uint64_t window_hash(const std::deque<journal::Sample>& w) {
  Fnv f;
  f.text(w.front().device);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const auto& s = w[i];
    for (int k = 0; k < 3; ++k) f.real(s.pos[k]);
    for (double q : s.rot) f.real(q);
    f.u64(static_cast<uint64_t>(s.buttons));
    if (i > 0) f.u64(static_cast<uint64_t>(std::llround((s.t - w[i - 1].t) * 1e6)));
  }
  return f.value();
}

/// A value a person types or a slider steps to (0.1, 0.25, 45): two students
/// agree on it by intent, not by copying, so it tells nothing.
bool is_simple(double v) {
  const double scaled = v * 100;
  return std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, std::abs(scaled));
}

bool close(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

/// The command's JSON with its floating-point numbers replaced by a marker
/// (collected into `numbers`) and its user left out.
nlohmann::json shape_of(const nlohmann::json& j, std::vector<double>& numbers) {
  if (j.is_number_float()) {
    numbers.push_back(j.get<double>());
    return "#";
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "user") out[it.key()] = shape_of(it.value(), numbers);
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : j) out.push_back(shape_of(x, numbers));
    return out;
  }
  return j;
}

struct SampleShare {
  std::size_t shared = 0;
  std::optional<double> shift;
};

SampleShare share_samples(const SessionFingerprint& a, const SessionFingerprint& b) {
  SampleShare s;
  std::vector<double> offsets;
  auto i = a.windows.begin(), j = b.windows.begin();
  while (i != a.windows.end() && j != b.windows.end()) {
    if (i->hash < j->hash) ++i;
    else if (j->hash < i->hash) ++j;
    else {
      ++s.shared;
      offsets.push_back(j->t - i->t);
      ++i;
      ++j;
    }
  }
  if (!offsets.empty()) {
    std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
    const double median = offsets[offsets.size() / 2];
    if (std::abs(median) > 1e-6) s.shift = median;
  }
  return s;
}

struct CommandShare {
  std::size_t commands = 0, numbers = 0;
  bool rounded = false;
};

CommandShare share_commands(const SessionFingerprint& a, const SessionFingerprint& b, double tolerance) {
  CommandShare s;
  std::unordered_map<uint64_t, std::vector<std::size_t>> by_shape;
  for (std::size_t k = 0; k < b.commands.size(); ++k)
    if (b.commands[k].telling > 0) by_shape[b.commands[k].shape].push_back(k);
  std::vector<bool> used(b.commands.size(), false);
  for (const auto& ca : a.commands) {
    if (ca.telling == 0) continue;
    const auto it = by_shape.find(ca.shape);
    if (it == by_shape.end()) continue;
    for (std::size_t k : it->second) {
      const auto& cb = b.commands[k];
      if (used[k] || cb.numbers.size() != ca.numbers.size()) continue;
      bool all = true, equal = true;
      std::size_t telling = 0;
      for (std::size_t n = 0; n < ca.numbers.size() && all; ++n) {
        all = close(ca.numbers[n], cb.numbers[n], tolerance);
        equal &= ca.numbers[n] == cb.numbers[n];
        telling += !is_simple(ca.numbers[n]) || !is_simple(cb.numbers[n]);
      }
      if (!all || telling == 0) continue;
      used[k] = true;
      ++s.commands;
      s.numbers += telling;
      s.rounded |= !equal;
      break;
    }
  }
  return s;
}

std::string percent(std::size_t part, std::size_t whole) {
  return whole ? std::to_string((100 * part + whole / 2) / whole) + " %" : "-";
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.3f s", s);
  return buf;
}

std::string describe(const CopyFinding& f) {
  std::vector<std::string> parts;
  if (f.identical_file) parts.push_back("identical files");
  else if (f.identical_records) parts.push_back("identical records, times included (the same session re-stored or renamed)");
  if (f.shared_windows > 0)
    parts.push_back(std::to_string(f.shared_windows) + " of " + std::to_string(f.windows) + " sample windows (" +
                    percent(f.shared_windows, f.windows) + ")" +
                    (f.time_shift ? ", the second's clock shifted by " + seconds(*f.time_shift) : ""));
  if (f.shared_numbers > 0)
    parts.push_back(std::to_string(f.shared_commands) + " commands whose " + std::to_string(f.shared_numbers) + " of " +
                    std::to_string(f.numbers) + " telling numbers agree" +
                    (f.rounded ? " (some only within rounding)" : " exactly"));
  std::string s = "share ";
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : "") + parts[i];
  return s;
}

}  // namespace

SessionFingerprint fingerprint_session(const std::string& path, const Exercise& exercise, const CopyOptions& options) {
  SessionFingerprint fp;
  fp.path = path;
  fp.student = std::filesystem::path(path).stem().string();
  try {
    fp.file_digest = session_file_digest(path);
    const auto reader = journal::open_journal_reader(path);
    const auto header = reader->header();
    if (auto it = header.fields.find("student");
        it != header.fields.end() && it->is_string() && !it->get<std::string>().empty())
      fp.student = it->get<std::string>();
    const std::size_t window = std::max<std::size_t>(options.window, 1);
    const std::size_t sampling = std::max<std::size_t>(options.window_sampling, 1);
    std::map<std::string, std::deque<journal::Sample>, std::less<>> recent;
    std::vector<SessionFingerprint::Window> windows;
    Fnv records;
    std::string bytes;
    reader->for_each(0, [&](std::size_t, const journal::Record& r) {
      bytes.clear();
      journal::append_canonical(bytes, r);
      records.bytes(bytes.data(), bytes.size());
      ++fp.records;
      if (const auto* s = std::get_if<journal::Sample>(&r)) {
        auto& w = recent[s->device];
        w.push_back(*s);
        if (w.size() > window) w.pop_front();
        if (w.size() == window && !std::all_of(w.begin(), w.end(), [&](const auto& x) { return same_pose(x, w.front()); })) {
          const uint64_t h = window_hash(w);
          if (h % sampling == 0) windows.push_back({h, w.front().t});
        }
      } else if (const auto* c = std::get_if<journal::CommandRecord>(&r)) {
        const nlohmann::json command(c->command);
        if (std::find(exercise.given.begin(), exercise.given.end(), command) != exercise.given.end()) return true;
        SessionFingerprint::Command fc;
        fc.seq = c->seq;
        Fnv f;
        f.text(shape_of(command, fc.numbers).dump());
        fc.shape = f.value();
        for (double v : fc.numbers) fc.telling += !is_simple(v);
        fp.telling_numbers += fc.telling;
        fp.commands.push_back(std::move(fc));
      }
      return true;
    });
    fp.records_digest = records.value();
    // Sorted by hash, each hash once (its earliest window), for the merge.
    std::stable_sort(windows.begin(), windows.end(), [](const auto& a, const auto& b) { return a.hash < b.hash; });
    windows.erase(std::unique(windows.begin(), windows.end(), [](const auto& a, const auto& b) { return a.hash == b.hash; }),
                  windows.end());
    fp.windows = std::move(windows);
  } catch (const std::exception& e) {
    fp.error = e.what();
    fp.windows.clear();
    fp.commands.clear();
    fp.telling_numbers = 0;
    fp.records = 0;
  }
  return fp;
}

std::vector<CopyFinding> find_copies(const std::vector<SessionFingerprint>& sessions, const CopyOptions& options) {
  std::vector<CopyFinding> out;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    for (std::size_t j = i + 1; j < sessions.size(); ++j) {
      const auto& a = sessions[i];
      const auto& b = sessions[j];
      if (!a.error.empty() || !b.error.empty()) continue;
      CopyFinding f;
      f.first = i;
      f.second = j;
      f.identical_file = !a.file_digest.empty() && a.file_digest == b.file_digest;
      f.identical_records = a.records > 0 && a.records == b.records && a.records_digest == b.records_digest;
      f.windows = std::min(a.windows.size(), b.windows.size());
      const SampleShare samples = share_samples(a, b);
      const bool samples_shared =
          samples.shared >= options.min_shared_windows &&
          static_cast<double>(samples.shared) >= options.min_shared_window_fraction * static_cast<double>(f.windows);
      const CommandShare commands = share_commands(a, b, options.number_tolerance);
      f.numbers = std::min(a.telling_numbers, b.telling_numbers);
      const bool commands_shared =
          commands.numbers >= options.min_shared_numbers &&
          static_cast<double>(commands.numbers) >= options.min_shared_number_fraction * static_cast<double>(f.numbers);
      if (!f.identical_file && !f.identical_records && !samples_shared && !commands_shared) continue;
      f.shared_windows = samples.shared;
      f.time_shift = samples.shift;
      f.shared_commands = commands.commands;
      f.shared_numbers = commands.numbers;
      f.rounded = commands.rounded;
      f.description = describe(f);
      out.push_back(std::move(f));
    }
  }
  return out;
}

nlohmann::ordered_json copies_to_json(const std::vector<SessionFingerprint>& sessions,
                                      const std::vector<CopyFinding>& copies) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& f : copies) {
    nlohmann::ordered_json j;
    j["sessions"] = {sessions[f.first].path, sessions[f.second].path};
    j["students"] = {sessions[f.first].student, sessions[f.second].student};
    j["identical_file"] = f.identical_file;
    j["identical_records"] = f.identical_records;
    j["samples"] = {{"shared_windows", f.shared_windows}, {"windows", f.windows}};
    if (f.time_shift) j["samples"]["time_shift"] = *f.time_shift;
    j["commands"] = {{"shared", f.shared_commands}, {"shared_numbers", f.shared_numbers},
                     {"numbers", f.numbers}, {"rounded", f.rounded}};
    j["description"] = f.description;
    out.push_back(std::move(j));
  }
  return out;
}

std::string copies_to_text(const std::vector<SessionFingerprint>& sessions, const std::vector<CopyFinding>& copies) {
  if (copies.empty()) return "copies: none found among " + std::to_string(sessions.size()) + " sessions\n";
  std::string s = "copies: " + std::to_string(copies.size()) + " pair" + (copies.size() == 1 ? "" : "s") +
                  " share more than chance (for the teacher to judge; no grade changed)\n";
  for (const auto& f : copies)
    s += "  " + sessions[f.first].student + " (" + sessions[f.first].path + ") and " + sessions[f.second].student +
         " (" + sessions[f.second].path + "): " + f.description + "\n";
  return s;
}

}  // namespace c3d::grader
