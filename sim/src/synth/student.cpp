// The student performing a script: its bookkeeping, the dispatch of each
// command to its gesture (student_pip.cpp, student_create.cpp,
// student_edit.cpp, student_animation.cpp, student_tools.cpp) and the check
// after each command that the session holds what the script does.
#include "synth/student.h"

#include "c3d/core/errors.h"
#include "c3d/core/scene_writer.h"
#include "synth/student_gestures.h"

namespace c3d::sim::synth::detail {

using nlohmann::ordered_json;

namespace {

/// object_to_json without what may differ between two namings of one construction.
ordered_json comparable(const Construction& c, const ObjectView& o) {
  ordered_json j = object_to_json(c, o);
  j.erase("id");
  j.erase("reason");  // names the inputs by id
  return j;
}

}  // namespace

Student::Student(Performer& performer, const SynthOptions& options)
    : p_(performer), opt_(options), exact_(!options.noise.any() && !options.desktop) {}

std::string Student::session_id(std::size_t line, const std::string& script_id) const {
  auto it = ids_.find(script_id);
  if (it == ids_.end()) fail(line, "internal: no session object for '" + script_id + "'");
  return it->second;
}

void Student::approximate(std::size_t line, const std::string& why) {
  notes_.push_back("line " + std::to_string(line) + ": " + why);
  exact_ = false;
}

void Student::fail(std::size_t line, const std::string& why) const { throw ScriptError(line, why); }

std::size_t Student::issued_since(std::size_t before) const {
  return p_.result().command_records.size() - before;
}

void Student::perform(const ScriptCommand& sc, int64_t user) {
  const std::string op = sc.command.value("op", "");
  if (op == "set" && sc.command.contains("drag")) return animate(sc, user);
  if (op == "set") return set(sc, user);
  if (op == "delete") return erase(sc, user);
  if (op == "undo" || op == "redo") return history(sc, user, op == "undo");
  if (op == "move") return drag({sc}, user);
  if (op == "point" || op == "point_on") return create_point(sc, user);
  if (op == "define_tool") return define_tool(sc, user);
  if (const UserTool* tool = reference_.find_tool(op)) return apply_tool(sc, user, *tool);
  create(sc, user);
}

// --- checks

void Student::check(std::size_t line, const std::string& script_id) {
  if (session().size() != reference_.size())
    fail(line, "the session holds " + std::to_string(session().size()) +
                   " objects after this command, the script " + std::to_string(reference_.size()));
  if (!exact_) return;
  if (script_id.empty()) return check_all(line);
  auto r = reference_.find(script_id);
  auto it = ids_.find(script_id);
  if (!r || it == ids_.end()) return;
  auto s = session().find(it->second);
  if (!s) fail(line, "internal: the session lost '" + it->second + "'");
  const ordered_json a = comparable(session(), *s), b = comparable(reference_, *r);
  if (a != b)
    fail(line, "performed with pen and PIP this gives " + a.dump() + " instead of " + b.dump());
}

void Student::check_all(std::size_t line) const {
  const auto refs = reference_.objects();
  const auto mine = p_.layer().construction().objects();
  if (refs.size() != mine.size())
    fail(line, "the session holds " + std::to_string(mine.size()) + " objects, the script " +
                   std::to_string(refs.size()));
  if (!exact_) return;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    auto it = ids_.find(refs[i].definition.id);
    if (it == ids_.end() || it->second != mine[i].definition.id)
      fail(line, "object " + std::to_string(i + 1) + " of the session is not the script's '" +
                     refs[i].definition.id + "'");
    const ordered_json a = comparable(p_.layer().construction(), mine[i]),
                       b = comparable(reference_, refs[i]);
    if (a != b)
      fail(line, "'" + refs[i].definition.id + "' is " + a.dump() + " in the session, " + b.dump() +
                     " in the script");
  }
}

}  // namespace c3d::sim::synth::detail
