#include "c3d/core/journal/session_summary.h"

#include <algorithm>
#include <set>

#include "c3d/core/journal/journal_recorder.h"

namespace c3d::journal {

namespace {

/// N of "hmdN", "penN", "pipN".
bool user_of_device(const std::string& name, int64_t& user) {
  for (const char* prefix : {"hmd", "pen", "pip"}) {
    const std::size_t n = std::char_traits<char>::length(prefix);
    if (name.size() > n && name.size() <= n + 9 && name.compare(0, n, prefix) == 0 &&
        std::all_of(name.begin() + static_cast<std::ptrdiff_t>(n), name.end(),
                    [](char c) { return c >= '0' && c <= '9'; })) {
      user = std::stoll(name.substr(n));
      return true;
    }
  }
  return false;
}

int64_t count_in(const nlohmann::ordered_json& data, const char* key) {
  if (!data.is_object() || !data.contains(key) || !data[key].is_number_integer()) return 0;
  return data[key].get<int64_t>();
}

}  // namespace

SessionSummary summarize_session(const JournalReader& reader) {
  SessionSummary s;
  s.header = reader.header();
  s.checkpoints = reader.checkpoint_seqs().size();
  std::map<std::string, DeviceSummary> devices;
  std::set<int64_t> users;
  double prev_t = 0;
  reader.for_each(0, [&](std::size_t i, const Record& r) {
    const double t = time_of(r);
    if (i == 0) s.first_t = s.last_t = t;
    if (i > 0 && t < prev_t) ++s.out_of_order;
    s.first_t = std::min(s.first_t, t);
    s.last_t = std::max(s.last_t, t);
    prev_t = t;
    ++s.records;
    if (const auto* x = std::get_if<Sample>(&r)) {
      ++s.samples;
      auto& d = devices[x->device];
      if (d.samples == 0) d.name = x->device, d.first_t = t;
      d.last_t = t;
      ++d.samples;
    } else if (const auto* c = std::get_if<CommandRecord>(&r)) {
      ++s.commands;
      users.insert(c->user);
      if (c->command.is_object() && c->command.contains("op")) {
        if (c->command["op"] == "undo") ++s.undos;
        if (c->command["op"] == "redo") ++s.redos;
      }
    } else {
      const auto& e = std::get<EventRecord>(r);
      ++s.events;
      ++s.events_by_key[e.key];
      if (e.key == kLossEventKey) {
        s.dropped_samples += count_in(e.data, "dropped");
        s.invalid_samples += count_in(e.data, "invalid");
      }
    }
    return true;
  });
  for (auto& [name, d] : devices) {
    int64_t u;
    if (user_of_device(name, u)) users.insert(u);
    s.devices.push_back(d);
  }
  s.users.assign(users.begin(), users.end());
  return s;
}

}  // namespace c3d::journal
