#include "diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "c3d/core/construction.h"
#include "c3d/core/errors.h"
#include "c3d/grader/value_match.h"

namespace c3d::grader {

namespace {

using nlohmann::json;

struct Confusion {
  std::vector<json> commands;  // the last makes the candidate object
  std::string note;
};

/// The operation's result as a sentence names it (the registry's title).
std::string title_of(const std::string& op) {
  const OperationSpec* spec = OperationRegistry::builtin().find(op);
  return spec ? spec->title : op;
}

json with_op(const json& base, const std::string& op, const std::string& id) {
  json c = {{"op", op}, {"curve", base["curve"]}, {"point", base["point"]}, {"id", id}};
  return c;
}

/// "(x, y, z), d m from P" with millimetres.
std::string place_text(const Vec3& at, const Vec3& p, const std::string& name) {
  char buf[160];
  auto z = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f), %.3f m from ", z(at.x()), z(at.y()), z(at.z()), (at - p).norm());
  return buf + name;
}

std::string point_name(const json& expect) {
  return expect.contains("point") && expect["point"].is_string() ? expect["point"].get<std::string>() : "the point";
}

/// Same result kind and the same field names in the same order.
bool same_inputs_and_result(const OperationSpec& a, const OperationSpec& b) {
  if (a.result != b.result || a.fields.size() != b.fields.size()) return false;
  for (std::size_t i = 0; i < a.fields.size(); ++i)
    if (a.fields[i].name != b.fields[i].name) return false;
  return true;
}

/// The confusions of a curve-and-point op, evaluated at the task's point.
std::vector<Confusion> curve_point_confusions(const json& e) {
  const std::string op = e["op"].get<std::string>();
  const std::string at = " at " + point_name(e);
  std::vector<Confusion> out;
  // The operations a student takes for this one: those with the same inputs
  // and the same kind of result (the curvature for the torsion, the normal
  // plane for the osculating one), in the registry's order.
  const OperationSpec* spec = OperationRegistry::builtin().find(op);
  if (spec)
    for (const auto& other : OperationRegistry::builtin().all())
      if (other.get() != spec && same_inputs_and_result(*other, *spec))
        out.push_back({{with_op(e, other->name, "__cand")},
                       "this is the " + other->title + at + ", not the " + spec->title});
  const json c_center = with_op(e, "curvature_center", "__cc");
  const json c_plane = with_op(e, "curvature_plane", "__cp");
  if (op == "tangent" || op == "curvature_axis") {
    out.push_back({{c_center, {{"op", "line"}, {"through", json::array({e["point"], "__cc"})}, {"id", "__cand"}}},
                   "this is the principal normal" + at + " (the line through it and the curvature centre), not the " + title_of(op)});
    out.push_back({{c_plane, {{"op", "line_normal_to_plane"}, {"plane", "__cp"}, {"point", e["point"]}, {"id", "__cand"}}},
                   "this is the binormal" + at + ", not the " + title_of(op)});
  }
  if (op == "osculating_sphere") {
    out.push_back({{c_center, {{"op", "sphere"}, {"center", "__cc"}, {"point", e["point"]}, {"id", "__cand"}}},
                   "this sphere is centred at the curvature centre" + at +
                       "; the osculating sphere's centre is the Meusnier point"});
  }
  return out;
}

std::vector<Confusion> sweep_confusions(const json& e) {
  const std::string op = e["op"].get<std::string>();
  std::vector<Confusion> out;
  auto negated = [&](const json& base) -> std::optional<json> {
    json c = base;
    for (const char* f : {"parameter", "height"})
      if (c.contains(f) && c[f].is_number()) {
        c[f] = -c[f].get<double>();
        return c;
      }
    return std::nullopt;
  };
  auto handedness = [&](const json& base) {
    for (const char* f : {"parameter", "height"})
      if (base.contains(f) && base[f].is_number()) return base[f].get<double>() > 0 ? "right" : "left";
    return "right";
  };
  if (op == "helix" || op == "helical_sweep") {
    if (auto c = negated(e)) {
      json cand = *c;
      cand["id"] = "__cand";
      const std::string want = handedness(e), got = want == std::string("right") ? "left" : "right";
      out.push_back(Confusion{std::vector<json>{cand}, std::string("this is ") + (got == "left" ? "a left" : "a right") + "-handed " +
                                 (op == "helix" ? "helix" : "helical sweep") + "; the task asks for a " + want + "-handed one"});
    }
  }
  auto add = [&](const json& command, const std::string& note) {
    out.push_back(Confusion{std::vector<json>{command}, note});
  };
  if (op == "helical_sweep" || op == "revolve") {
    json c = {{"op", "general_sweep"}, {"path", e["axis"]}, {"id", "__cand"}};
    c["profiles"] = json::array({e["profile"]});
    add(c, "this is a translation sweep of the profile along the axis, not a rotation about it");
  }
  if (op == "helical_sweep") {
    json c = {{"op", "revolve"}, {"profile", e["profile"]}, {"axis", e["axis"]}, {"id", "__cand"}};
    add(c, "this is a surface of revolution (a rotation without rise), not a helical sweep");
  }
  if (op == "general_sweep" && e.contains("profiles") && e["profiles"].is_array() && !e["profiles"].empty()) {
    json r = {{"op", "revolve"}, {"profile", e["profiles"][0]}, {"axis", e["path"]}, {"id", "__cand"}};
    add(r, "this is a rotation of the profile about the path (a surface of revolution), not a translation along it");
  }
  return out;
}

/// The confusion of a locus: the path of the driver itself (the curve the
/// driver runs on) for the curve that the traced point follows.
std::vector<Confusion> locus_confusions(const json& e) {
  std::vector<Confusion> out;
  if (!e.contains("driver") || !e["driver"].is_string()) return out;
  const std::string driver = e["driver"].get<std::string>();
  json c = {{"op", "locus"}, {"point", driver}, {"driver", driver}, {"id", "__cand"}};
  if (e.contains("range")) c["range"] = e["range"];
  out.push_back(Confusion{std::vector<json>{c}, "this is the path of the driver " + driver +
                                                    " itself; the task asks for the locus of " + point_name(e)});
  return out;
}

/// A scratch construction: the given objects and the task's reference
/// construction except its last command.
std::unique_ptr<Construction> scratch(const Exercise& ex, const Task& task) {
  auto c = std::make_unique<Construction>();
  for (const auto& g : ex.given) c->apply(g);
  for (std::size_t i = 0; i + 1 < task.expect.size(); ++i) c->apply(task.expect[i]);
  return c;
}

std::optional<Value> value_of(const Construction& c, const std::string& id) {
  auto o = c.find(id);
  if (!o || !o->evaluation.defined()) return std::nullopt;
  return *o->evaluation.value;
}

/// The student's object compared with the same op at other points of the
/// curve: the curvature circle, centre, plane ... of another point, and, for
/// circles and radii, the radius 1/kappa of another point.
std::string another_point(const Exercise& ex, const Task& task, const Value& student) {
  const json& e = task.expect.back();
  if (!e.contains("curve") || !e.contains("point") || !e["curve"].is_string()) return "";
  auto c = scratch(ex, task);
  auto curve_obj = c->find(e["curve"].get<std::string>());
  if (!curve_obj || !curve_obj->evaluation.defined()) return "";
  const CurvePtr curve = as_curve(*curve_obj->evaluation.value);
  const auto p_ref = value_of(*c, e["point"].get<std::string>());
  if (!curve || !p_ref || !std::holds_alternative<PointValue>(*p_ref)) return "";
  const Vec3 p = std::get<PointValue>(*p_ref).point;
  const double t0 = curve->first_parameter(), t1 = curve->last_parameter();
  const Vec3 start = curve->point(t0);
  c->apply({{"op", "point_on"}, {"object", e["curve"]}, {"near", {start.x(), start.y(), start.z()}}, {"id", "__q"}});
  json cand = e;
  cand["point"] = "__q";
  cand["id"] = "__cand";
  c->apply(cand);
  const bool radius_like = kind_of(student) == Kind::Circle || kind_of(student) == Kind::Scalar;
  if (radius_like) c->apply({{"op", "curvature_radius"}, {"curve", e["curve"]}, {"point", "__q"}, {"id", "__rho"}});
  // Scores of the candidate at curve parameter t: the whole object, and the
  // radius alone (circles and scalars against rho there).
  auto place_q = [&](double t) -> std::optional<Vec3> {
    const Vec3 q = curve->point(t);
    c->apply({{"op", "move"}, {"id", "__q"}, {"to", {q.x(), q.y(), q.z()}}});
    const auto qv = value_of(*c, "__q");
    if (!qv) return std::nullopt;
    return std::get<PointValue>(*qv).point;
  };
  auto whole_score = [&](double t) {
    if (!place_q(t)) return HUGE_VAL;
    const auto v = value_of(*c, "__cand");
    return v ? match_values(student, *v, task.tolerance).score : HUGE_VAL;
  };
  auto radius_score = [&](double t) {
    if (!place_q(t)) return HUGE_VAL;
    const auto rho = value_of(*c, "__rho");
    if (!rho) return HUGE_VAL;
    const double r = std::get<ScalarValue>(*rho).value;
    const double s = kind_of(student) == Kind::Circle ? std::get<CircleValue>(student).radius
                                                      : std::get<ScalarValue>(student).value;
    return std::abs(s - r) / std::max(task.tolerance.absolute, task.tolerance.relative * std::abs(r));
  };
  // Coarse samples, then a golden-section search between the best sample's
  // neighbours: the match must hold within the task's tolerance.
  auto search = [&](const std::function<double(double)>& score) -> std::optional<Vec3> {
    constexpr int kSamples = 96;
    int best = -1;
    double best_score = HUGE_VAL;
    auto param = [&](int i) { return t0 + (t1 - t0) * i / kSamples; };
    for (int i = 0; i <= kSamples; ++i)
      if (const double sc = score(param(i)); sc < best_score) best_score = sc, best = i;
    if (best < 0) return std::nullopt;
    double a = param(std::max(best - 1, 0)), b = param(std::min(best + 1, kSamples));
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = score(x1), f2 = score(x2);
    for (int it = 0; it < 40; ++it) {
      if (f1 < f2) b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = score(x1);
      else a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = score(x2);
    }
    const double t = f1 < f2 ? x1 : x2;
    if (std::min({f1, f2, best_score}) > 1.0) return std::nullopt;
    if (best_score < std::min(f1, f2)) return place_q(param(best));
    return place_q(t);
  };
  const std::string concept_name = title_of(e["op"].get<std::string>());
  auto where = [&](const Vec3& at) { return place_text(at, p, point_name(e)); };
  if (auto at = search(whole_score); at && (*at - p).norm() > 1e-6)
    return "this is the " + concept_name + " at another point of the curve " + where(*at);
  if (radius_like)
    if (auto at = search(radius_score); at && (*at - p).norm() > 1e-6)
      return std::string(kind_of(student) == Kind::Circle ? "its radius" : "this value") +
             " is the radius of curvature 1/kappa at another point of the curve " + where(*at);
  return "";
}

/// The same surface op (principal curvatures, tangent plane, surface normal,
/// surface frame) at another point of the surface: a grid over the
/// parameters, then a compass search around the best node.
std::string another_surface_point(const Exercise& ex, const Task& task, const Value& student) {
  const json& e = task.expect.back();
  if (!e.contains("surface") || !e.contains("point") || !e["surface"].is_string() || e.contains("direction")) return "";
  auto c = scratch(ex, task);
  auto surface_obj = c->find(e["surface"].get<std::string>());
  if (!surface_obj || !surface_obj->evaluation.defined()) return "";
  const SurfacePtr surface = as_surface(*surface_obj->evaluation.value);
  const auto p_ref = value_of(*c, e["point"].get<std::string>());
  if (!surface || surface->is_unbounded() || !p_ref || !std::holds_alternative<PointValue>(*p_ref)) return "";
  const Vec3 p = std::get<PointValue>(*p_ref).point;
  const ParameterBounds b = surface->bounds();
  const Vec3 q0 = surface->point(0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1));
  c->apply({{"op", "point_on"}, {"object", e["surface"]}, {"near", {q0.x(), q0.y(), q0.z()}}, {"id", "__q"}});
  json cand = e;
  cand["point"] = "__q";
  cand["id"] = "__cand";
  c->apply(cand);
  auto score = [&](double u, double v) {
    u = std::clamp(u, b.u0, b.u1), v = std::clamp(v, b.v0, b.v1);
    const Vec3 q = surface->point(u, v);
    c->apply({{"op", "move"}, {"id", "__q"}, {"to", {q.x(), q.y(), q.z()}}});
    const auto cv = value_of(*c, "__cand");
    return cv ? match_values(student, *cv, task.tolerance).score : HUGE_VAL;
  };
  constexpr int kGrid = 16;
  double bu = b.u0, bv = b.v0, best = HUGE_VAL;
  for (int i = 0; i <= kGrid; ++i)
    for (int j = 0; j <= kGrid; ++j) {
      const double u = b.u0 + (b.u1 - b.u0) * i / kGrid, v = b.v0 + (b.v1 - b.v0) * j / kGrid;
      if (const double sc = score(u, v); sc < best) best = sc, bu = u, bv = v;
    }
  double du = (b.u1 - b.u0) / kGrid, dv = (b.v1 - b.v0) / kGrid;
  for (int it = 0; it < 60 && best > 1.0; ++it) {
    bool improved = false;
    for (auto [su, sv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      if (const double sc = score(bu + su * du, bv + sv * dv); sc < best) {
        best = sc, bu = std::clamp(bu + su * du, b.u0, b.u1), bv = std::clamp(bv + sv * dv, b.v0, b.v1);
        improved = true;
      }
    if (!improved) du /= 2, dv /= 2;
  }
  if (best > 1.0) return "";
  const Vec3 at = surface->point(bu, bv);
  if ((at - p).norm() < 1e-6) return "";
  return "this is the same construction at another point of the surface " + place_text(at, p, point_name(e));
}

}  // namespace

std::string diagnose_fields_confusion(const Task& task, const Value& student) {
  // A value worked out on paper: the reciprocal (curvature for radius, and
  // back) is the classic slip.
  if (task.has_expect() || !std::holds_alternative<ScalarValue>(student)) return "";
  auto it = task.fields.find("value");
  if (it == task.fields.end() || !it->is_number()) return "";
  const double want = it->get<double>(), got = std::get<ScalarValue>(student).value;
  if (want == 0 || got == 0) return "";
  const double allowed = std::max(task.tolerance.absolute, task.tolerance.relative * std::abs(1 / want));
  if (std::abs(got - 1 / want) <= allowed)
    return "this value is the reciprocal of the expected one (a curvature for a radius of curvature, or back)";
  return "";
}

std::string diagnose_confusion(const Exercise& ex, const Task& task, const Value& student) {
  if (!task.has_expect()) return "";
  const json& e = task.expect.back();
  const std::string op = e.value("op", "");
  std::vector<Confusion> confusions;
  if (op == "locus") confusions = locus_confusions(e);
  else if (e.contains("curve") && e.contains("point")) confusions = curve_point_confusions(e);
  else confusions = sweep_confusions(e);
  try {
    for (const Confusion& conf : confusions) {
      auto c = scratch(ex, task);
      try {
        for (const auto& cmd : conf.commands) c->apply(cmd);
      } catch (const Error&) {
        continue;  // this confusion cannot be built here
      }
      auto v = value_of(*c, "__cand");
      if (v && match_values(student, *v, task.tolerance).matches) return conf.note;
    }
    std::string note = another_point(ex, task, student);
    if (note.empty()) note = another_surface_point(ex, task, student);
    return note;
  } catch (const Error&) {
    return "";
  }
}

}  // namespace c3d::grader
