// The self-check from the PIP: Check asks (a "check_request" event); a front
// end that can grade (the classroom's room) answers through answer_check,
// whose "check" event and status line show per task done / not yet and the
// diagnosis note as a hint. The layer itself grades nothing.
#include <algorithm>

#include "interaction/layer_impl.h"

namespace c3d::interaction {

using detail::ordered_json;

void InteractionLayer::Impl::press_check(LayerOutput& out, double t, UserState& u) {
  if (!opt.self_check) {
    set_status(out, t, u, "Check: this session's exercise offers no self-check", true);
    return;
  }
  if (opt.max_checks > 0 && u.checks >= opt.max_checks) {
    set_status(out, t, u,
               "Check: no checks left (" + std::to_string(opt.max_checks) + " of " +
                   std::to_string(opt.max_checks) + " used)",
               true);
    return;
  }
  ++u.checks;
  ordered_json data = {{"user", u.user}, {"n", u.checks}};
  if (opt.max_checks > 0) data["left"] = opt.max_checks - u.checks;
  emit(out, t, "check_request", std::move(data));
  set_status(out, t, u, "Check " + std::to_string(u.checks) + ": asking the grader", false);
}

LayerOutput InteractionLayer::answer_check(int64_t user, double t, const nlohmann::ordered_json& answer) {
  Impl& m = *impl_;
  LayerOutput out;
  detail::UserState& u = m.user(user);
  const int64_t n = answer.value("n", int64_t{0});
  ordered_json data = {{"user", user}, {"n", n}};
  std::string text = "Check " + std::to_string(n) + ": ";
  std::string hints;
  if (!answer.value("graded", false)) {
    const std::string why = answer.value("error", std::string("the grader could not grade the session"));
    data["graded"] = false;
    data["error"] = why;
    text += "not graded: " + why;
  } else {
    ordered_json tasks = ordered_json::array();
    std::size_t done = 0, total = 0;
    for (const auto& task : answer.value("tasks", ordered_json::array())) {
      const bool ok = task.value("done", false);
      const std::string name = task.value("name", std::string()), note = task.value("note", std::string());
      done += ok;
      ++total;
      tasks.push_back({{"name", name}, {"done", ok}, {"note", note}});
      if (!ok) hints += (hints.empty() ? "" : " | ") + name + ": not yet" + (note.empty() ? "" : " - " + note);
    }
    data["graded"] = true;
    data["done"] = done;
    data["total"] = total;
    data["tasks"] = std::move(tasks);
    text += std::to_string(done) + " of " + std::to_string(total) + " tasks done";
  }
  if (m.opt.max_checks > 0) {
    data["left"] = std::max<int64_t>(0, m.opt.max_checks - u.checks);
    text += " (" + std::to_string(std::max<int64_t>(0, m.opt.max_checks - u.checks)) + " checks left)";
  }
  // The hints take the help area until the pen hovers another widget (the
  // pen resting on Check keeps them).
  u.help = hints.empty() ? text : hints;
  m.emit(out, t, "check", std::move(data));
  m.emit(out, t, "hover",
         {{"user", user},
          {"widget", u.hovered.empty() ? ordered_json(nullptr) : ordered_json(u.hovered)},
          {"help", u.help}});
  m.set_status(out, t, u, text, false);
  return out;
}

}  // namespace c3d::interaction
