#include "synth/performer.h"

#include <algorithm>
#include <cmath>

#include "c3d/core/interaction/desktop_rig.h"
#include "c3d/sim/synth/motion.h"

namespace c3d::sim::synth::detail {

using interaction::DeviceType;
using interaction::InteractionLayer;
using interaction::LayerOutput;

namespace {

/// Keys per second in desktop mode (a student's auto-repeat).
constexpr double kKeyRate = 20;
/// The head's gaze follows the pen with this time constant (seconds).
constexpr double kGazeLag = 0.25;
/// Heights over the panel (metres): approaching, pressing.
constexpr double kAbovePanel = 0.06, kOnPanel = 0.006;
/// The journal commits every this many ticks.
constexpr int64_t kFlushTicks = 240;
/// The synthesizer's stream of SeededRandom (the bundled recordings were
/// synthesized with it: changing it changes every synthesized session).
constexpr uint64_t kSynthStream = 0x6a09e667f3bcc909ULL;

Eigen::Quaterniond small_rotation(SeededRandom& r, double sigma_degrees) {
  const double s = sigma_degrees * M_PI / 180.0;
  const Vec3 w(r.normal() * s, r.normal() * s, r.normal() * s);
  const double angle = w.norm();
  if (angle == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

}  // namespace

Performer::Performer(InteractionLayer& layer, const SynthOptions& options,
                     journal::JournalWriter& out, std::vector<Body> bodies)
    : layer_(layer),
      opt_(options),
      out_(out),
      bodies_(std::move(bodies)),
      motion_(SeededRandom(options.seed, kSynthStream).fork(1)),
      jitter_(SeededRandom(options.seed, kSynthStream).fork(2)),
      drops_(SeededRandom(options.seed, kSynthStream).fork(3)) {
  if (opt_.desktop) opt_.rate = kKeyRate;
  latency_ticks_ = static_cast<int64_t>(std::llround(opt_.noise.latency * opt_.rate));
  for (Body& b : bodies_) b.gaze = b.tip;
}

Body& Performer::body(int64_t user) {
  for (Body& b : bodies_)
    if (b.user == user) return b;
  throw ScriptError(0, "no user " + std::to_string(user) + " in this session");
}
const Body& Performer::body(int64_t user) const { return const_cast<Performer*>(this)->body(user); }

double Performer::time() const {
  // Whole nanoseconds, so that the journal stores times compactly and exactly.
  const auto ns = static_cast<int64_t>(std::floor(double(tick_) * 1e9 / opt_.rate));
  return static_cast<double>(ns) / 1e9;
}

std::array<Pose, 3> Performer::intended(Body& b) {
  const double alpha = 1.0 - std::exp(-1.0 / (opt_.rate * kGazeLag));
  b.gaze += (b.tip - b.gaze) * alpha;
  Vec3 lean = b.gaze - b.head;
  lean.z() = 0;
  const Vec3 eye = lean.norm() > 1e-9 ? Vec3(b.head + 0.04 * lean.normalized()) : b.head;
  Pose hmd{eye, look_at(eye, b.gaze)};
  Pose pen{b.tip, pen_orientation(b.hand, b.tip)};
  return {hmd, b.pip, pen};
}

journal::Sample Performer::observe(const Pose& pose, DeviceType d, int64_t user, int64_t buttons) {
  journal::Sample s;
  s.t = time();
  s.device = interaction::device_name(d, user);
  Vec3 p = pose.position;
  Eigen::Quaterniond q = pose.rotation;
  if (opt_.noise.position > 0)
    p += Vec3(jitter_.normal(), jitter_.normal(), jitter_.normal()) * opt_.noise.position;
  if (opt_.noise.rotation > 0) q = (small_rotation(jitter_, opt_.noise.rotation) * q).normalized();
  s.pos = p;
  s.rot = {q.w(), q.x(), q.y(), q.z()};
  s.buttons = buttons;
  return s;
}

void Performer::record(LayerOutput&& out) {
  for (const auto& c : out.commands) {
    out_.append(journal::Record(c));
    result_.command_records.push_back(c);
    ++result_.commands;
  }
  for (const auto& e : out.events) {
    out_.append(journal::Record(e));
    ++result_.events;
  }
}

void Performer::maybe_flush() {
  if (++unflushed_ >= kFlushTicks) {
    out_.flush();
    unflushed_ = 0;
  }
}

void Performer::tick() {
  if (opt_.desktop) {  // the virtual devices only change with keys
    ++tick_;
    return;
  }
  for (Body& b : bodies_) {
    b.history.push_back(intended(b));
    while (static_cast<int64_t>(b.history.size()) > latency_ticks_ + 1) b.history.pop_front();
    const std::array<Pose, 3>& seen = b.history.front();  // latency_ticks_ old
    const DeviceType types[3] = {DeviceType::Hmd, DeviceType::Pip, DeviceType::Pen};
    for (int i = 0; i < 3; ++i) {
      journal::Sample s = observe(seen[i], types[i], b.user, i == 2 && b.button ? 1 : 0);
      if (opt_.noise.drop > 0 && drops_.uniform() < opt_.noise.drop) continue;
      out_.append(journal::Record(s));
      ++result_.samples;
      record(layer_.feed(s));
    }
  }
  result_.duration = time();
  ++tick_;
  maybe_flush();
}

void Performer::dwell(int64_t, double seconds) {
  const auto n = std::max<int64_t>(1, std::llround(seconds * opt_.tempo * opt_.rate));
  for (int64_t i = 0; i < n; ++i) tick();
}

void Performer::reach(int64_t user, const Vec3& target, double duration_scale) {
  if (opt_.desktop) return desktop_reach(user, target);
  Body& b = body(user);
  const Vec3 from = b.tip;
  const double d = (target - from).norm();
  if (d == 0) return;
  // Durations vary a little from reach to reach, as a person's do.
  const double seconds =
      reach_duration(d) * duration_scale * opt_.tempo * motion_.uniform(0.9, 1.1);
  const auto n = std::max<int64_t>(2, std::llround(seconds * opt_.rate));
  for (int64_t i = 1; i <= n; ++i) {
    b.tip = i == n ? target : minimum_jerk(from, target, double(i) / double(n));
    tick();
  }
}

void Performer::set_button(int64_t user, bool down) {
  if (opt_.desktop) {
    key(user, "space", down);
    ++tick_;
    return;
  }
  body(user).button = down;
  tick();
}

void Performer::click(int64_t user, const Vec3& tip) {
  if (opt_.desktop) {
    desktop_reach(user, reachable(user, tip));
  } else {
    const Body& b = body(user);
    const Vec3 local = b.pip.to_local(b.tip);
    if (at_any_pip(b.tip)) reach(user, panel_point(user, local.x(), local.y(), kAbovePanel), 0.6);
    reach(user, tip);
  }
  dwell(user, 0.12);
  set_button(user, true);
  dwell(user, 0.08);
  set_button(user, false);
  dwell(user, 0.06);
}

std::optional<interaction::Widget> Performer::widget(int64_t user, const std::string& name) const {
  for (const auto& w : layer_.widgets(user))
    if (w.name == name) return w;
  return std::nullopt;
}

Vec3 Performer::panel_point(int64_t user, double x, double y, double z) const {
  if (opt_.desktop) {
    auto p = layer_.panel_to_world(user, Vec3(x, y, z));
    return p ? *p : interaction::DesktopRig::home_pip().to_world(Vec3(x, y, z));
  }
  return body(user).pip.to_world(Vec3(x, y, z));
}

bool Performer::at_any_pip(const Vec3& p) const {
  using G = interaction::PanelGeometry;
  auto on = [&](const Pose& pip) {
    const Vec3 q = pip.to_local(p);
    // A margin around the panel and its slab: a jittering pen must not touch it.
    return std::abs(q.x()) <= G::kHalfWidth + 0.02 && std::abs(q.y()) <= G::kHalfHeight + 0.02 &&
           q.z() >= -G::kBelow - 0.02 && q.z() <= G::kAbove + 0.02;
  };
  if (opt_.desktop) {
    for (int64_t u : layer_.users())
      if (auto pip = layer_.view(u).pip; pip && on(*pip)) return true;
    return on(interaction::DesktopRig::home_pip());
  }
  for (const Body& b : bodies_)
    if (on(b.pip)) return true;
  return false;
}

Vec3 Performer::tip(int64_t user) const {
  if (opt_.desktop) {
    auto v = layer_.view(user);
    return v.pen ? v.pen->position : interaction::DesktopRig::home_pen().position;
  }
  return body(user).tip;
}

void Performer::press_widget(int64_t user, const std::string& name) {
  press_slider(user, name, -1);
}

void Performer::press_slider(int64_t user, const std::string& name, double fraction) {
  const auto w = widget(user, name);
  if (!w) throw ScriptError(0, "internal: the widget '" + name + "' is not on the panel");
  const double x = fraction < 0 ? w->rect.center().x()
                                : w->rect.x0 + fraction * (w->rect.x1 - w->rect.x0);
  const double y = w->rect.center().y();
  if (opt_.desktop) {
    // The grid point of the virtual pen inside the widget and the slab nearest its centre.
    const Vec3 goal = panel_point(user, x, y, 0.01);
    const Vec3 base = reachable(user, goal);
    std::optional<Vec3> best;
    const auto pip = layer_.view(user).pip.value_or(interaction::DesktopRig::home_pip());
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        for (int k = -3; k <= 3; ++k) {
          const Vec3 p = base + Vec3(i, j, k) * interaction::DesktopRig::kStep;
          const Vec3 q = pip.to_local(p);
          const double m = 0.0015;
          if (q.x() < w->rect.x0 + m || q.x() > w->rect.x1 - m || q.y() < w->rect.y0 + m ||
              q.y() > w->rect.y1 - m || q.z() < -0.005 || q.z() > 0.025)
            continue;
          if (!best || (p - goal).norm() < (*best - goal).norm()) best = p;
        }
    if (!best) throw ScriptError(0, "internal: the virtual pen cannot reach '" + name + "'");
    desktop_reach(user, *best);
    set_button(user, true);
    set_button(user, false);
    return;
  }
  const Body& b = body(user);
  const Vec3 local = b.pip.to_local(b.tip);
  if (at_any_pip(b.tip)) reach(user, panel_point(user, local.x(), local.y(), kAbovePanel), 0.6);
  reach(user, panel_point(user, x, y, kAbovePanel));
  reach(user, panel_point(user, x, y, kOnPanel), 0.7);
  dwell(user, 0.1);
  set_button(user, true);
  dwell(user, 0.08);
  set_button(user, false);
  dwell(user, 0.04);
  reach(user, panel_point(user, x, y, kAbovePanel), 0.6);
}

void Performer::drag(int64_t user, const Vec3& from, const std::vector<Vec3>& path) {
  if (opt_.desktop) {
    desktop_reach(user, reachable(user, from));
    set_button(user, true);
    for (const Vec3& p : path) desktop_reach(user, reachable(user, p));
    set_button(user, false);
    return;
  }
  const Body& b = body(user);
  const Vec3 local = b.pip.to_local(b.tip);
  if (at_any_pip(b.tip)) reach(user, panel_point(user, local.x(), local.y(), kAbovePanel), 0.6);
  reach(user, from);
  dwell(user, 0.15);
  set_button(user, true);
  dwell(user, 0.1);
  for (const Vec3& p : path) {
    reach(user, p, 1.3);  // a drag is slower than a free reach
    dwell(user, 0.05);
  }
  dwell(user, 0.1);
  set_button(user, false);
  dwell(user, 0.06);
}

void Performer::finish() {
  if (!opt_.desktop)
    for (Body& b : bodies_) b.button = false;
  dwell(0, 0.5);
  out_.flush();
}

// --- desktop mode

void Performer::key(int64_t user, const std::string& k, bool down) {
  desktop_start(user);
  interaction::KeyEvent e;
  e.t = time();
  e.user = user;
  e.key = k;
  e.down = down;
  LayerOutput o = layer_.feed_key(e);
  out_.append(journal::Record(journal::EventRecord{
      e.t, "key", {{"user", user}, {"key", k}, {"down", down}}}));
  ++result_.events;
  for (const auto& s : o.samples) {
    out_.append(journal::Record(s));
    ++result_.samples;
  }
  record(std::move(o));
  result_.duration = time();
  maybe_flush();
}

void Performer::desktop_start(int64_t user) {
  if (desktop_started_[user]) return;
  desktop_started_[user] = true;
  key(user, "1");  // the first key brings the virtual devices to their home poses
  ++tick_;
}

Vec3 Performer::reachable(int64_t user, const Vec3& p) const {
  const Vec3 cur = tip(user);
  const double s = interaction::DesktopRig::kStep;
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = cur[i] + std::round((p[i] - cur[i]) / s) * s;
  return out;
}

void Performer::desktop_reach(int64_t user, const Vec3& target) {
  desktop_start(user);
  const double s = interaction::DesktopRig::kStep;
  // Depth (y) last when coming to the panel, first when leaving it, so the
  // pen enters and leaves the slab over the panel straight.
  const bool leaving = at_any_pip(tip(user));
  const int order_in[3] = {0, 2, 1}, order_out[3] = {1, 0, 2};
  const int* order = leaving ? order_out : order_in;
  for (int a = 0; a < 3; ++a) {
    const int axis = order[a];
    const auto n = static_cast<int64_t>(std::llround((target[axis] - tip(user)[axis]) / s));
    static const char* plus[3] = {"right", "up", "page_up"};
    static const char* minus[3] = {"left", "down", "page_down"};
    for (int64_t i = 0; i < std::abs(n); ++i) {
      key(user, n > 0 ? plus[axis] : minus[axis]);
      ++tick_;
    }
  }
}

}  // namespace c3d::sim::synth::detail
