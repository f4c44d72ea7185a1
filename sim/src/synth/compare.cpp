#include "c3d/sim/synth/compare.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/scene_writer.h"

namespace c3d::sim::synth {

namespace {

using nlohmann::ordered_json;

/// The first path at which a and b differ, or "".
std::string differ(const ordered_json& a, const ordered_json& b, const CompareTolerance& tol,
                   const std::string& path) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    const double bound = tol.absolute + tol.relative * std::max(std::abs(x), std::abs(y));
    return std::abs(x - y) <= bound || x == y ? "" : path;
  }
  if (a.type() != b.type()) return path;
  if (a.is_array()) {
    if (a.size() != b.size()) return path;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = differ(a[i], b[i], tol, path + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    return "";
  }
  if (a.is_object()) {
    if (a.size() != b.size()) return path.empty() ? "the fields" : path;
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return path + (path.empty() ? "" : ".") + it.key();
      if (auto d = differ(*it, b[it.key()], tol, path + (path.empty() ? "" : ".") + it.key());
          !d.empty())
        return d;
    }
    return "";
  }
  return a == b ? "" : path;
}

const ordered_json* at_path(const ordered_json& j, const std::string& path) {
  // Only for the message: the top-level field of the path.
  const std::string key = path.substr(0, path.find_first_of(".["));
  return j.contains(key) ? &j[key] : nullptr;
}

}  // namespace

std::optional<std::string> compare_constructions(const Construction& script,
                                                 const Construction& session,
                                                 const std::map<std::string, std::string>& ids,
                                                 const CompareTolerance& tolerance) {
  const auto a = script.objects();
  const auto b = session.objects();
  if (a.size() != b.size())
    return "the script has " + std::to_string(a.size()) + " objects, the session " +
           std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& id = a[i].definition.id;
    const std::string what = "object " + std::to_string(i + 1) + " ('" + id + "', " +
                             a[i].definition.op->name + ")";
    auto it = ids.find(id);
    if (it == ids.end()) return what + " has no session object";
    if (it->second != b[i].definition.id)
      return what + " is '" + b[i].definition.id + "' in the session, not '" + it->second + "'";
    ordered_json x = object_to_json(script, a[i]), y = object_to_json(session, b[i]);
    for (auto* j : {&x, &y}) {
      j->erase("id");
      j->erase("reason");
    }
    if (const std::string d = differ(x, y, tolerance, ""); !d.empty()) {
      const ordered_json* u = at_path(x, d);
      const ordered_json* v = at_path(y, d);
      return what + ": " + (d.empty() ? "differs" : d) + " is " + (u ? u->dump() : "absent") +
             " in the script, " + (v ? v->dump() : "absent") + " in the session";
    }
  }
  return std::nullopt;
}

}  // namespace c3d::sim::synth
