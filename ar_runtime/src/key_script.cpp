// Key files (key_source.h): parsing with errors naming the line, and the
// source that hands the keys out by their recorded times.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/desktop_keys.h"
#include "c3d/ar_runtime/key_source.h"
#include "c3d/core/number_text.h"

namespace c3d::ar {
namespace {

std::string known_keys() {
  std::string out;
  for (const auto& k : desktop_key_names()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

interaction::KeyEvent parse_line(const std::string& text, const std::string& where, double previous_t) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ArError(where + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw ArError(where + ": a key event is a JSON object like {\"t\": 0.5, \"key\": \"right\"}");
  for (const auto& [field, value] : j.items())
    if (field != "t" && field != "key" && field != "down")
      throw ArError(where + ": unknown field \"" + field + "\" (fields: t, key, down)");
  interaction::KeyEvent k;
  if (!j.contains("t")) throw ArError(where + ": \"t\" (the key's time in seconds) is missing");
  if (!j["t"].is_number()) throw ArError(where + ": \"t\" is not a number (seconds)");
  k.t = j["t"].get<double>();
  if (!std::isfinite(k.t) || k.t < 0) throw ArError(where + ": t " + number_text(k.t) + " is not a time >= 0");
  if (k.t > kMaxKeyTime)
    throw ArError(where + ": t " + number_text(k.t) + " is more than a day (" + number_text(kMaxKeyTime) +
                  " s; t is in seconds from the session's start)");
  if (k.t < previous_t)
    throw ArError(where + ": t " + number_text(k.t) + " is before the previous key's " + number_text(previous_t) +
                  " (keys are in time order)");
  if (!j.contains("key")) throw ArError(where + ": \"key\" (a key name) is missing");
  if (!j["key"].is_string()) throw ArError(where + ": \"key\" is not a string (a key name)");
  k.key = j["key"].get<std::string>();
  const auto& names = desktop_key_names();
  if (std::find(names.begin(), names.end(), k.key) == names.end())
    throw ArError(where + ": unknown key \"" + k.key + "\" (keys: " + known_keys() + ")");
  if (j.contains("down")) {
    if (!j["down"].is_boolean()) throw ArError(where + ": \"down\" is true or false");
    k.down = j["down"].get<bool>();
  }
  return k;
}

class ScriptKeySource final : public KeySource {
 public:
  explicit ScriptKeySource(std::vector<interaction::KeyEvent> keys) : keys_(std::move(keys)) {}
  KeyPoll poll(double until) override {
    KeyPoll p;
    while (next_ < keys_.size() && keys_[next_].t < until) p.keys.push_back(keys_[next_++]);
    p.quit = next_ == keys_.size();
    return p;
  }

 private:
  std::vector<interaction::KeyEvent> keys_;
  std::size_t next_ = 0;
};

}  // namespace

std::vector<interaction::KeyEvent> parse_key_script(std::istream& in, const std::string& name) {
  std::vector<interaction::KeyEvent> keys;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    keys.push_back(parse_line(line, name + ":" + std::to_string(n), keys.empty() ? 0.0 : keys.back().t));
  }
  if (keys.empty()) throw ArError(name + ": no keys (one JSON object a line, like {\"t\": 0.5, \"key\": \"right\"})");
  return keys;
}

std::vector<interaction::KeyEvent> read_key_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ArError("key file " + path + ": cannot be read");
  return parse_key_script(in, path);
}

std::unique_ptr<KeySource> make_script_key_source(std::vector<interaction::KeyEvent> keys) {
  const auto by_time = [](const interaction::KeyEvent& a, const interaction::KeyEvent& b) { return a.t < b.t; };
  if (!std::is_sorted(keys.begin(), keys.end(), by_time)) throw ArError("scripted keys are not in time order");
  return std::make_unique<ScriptKeySource>(std::move(keys));
}

}  // namespace c3d::ar
