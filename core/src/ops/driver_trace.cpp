#include "ops/driver_trace.h"

#include <algorithm>

#include "build_evaluation.h"

namespace c3d::ops {

namespace {

int ref_slot(const OperationSpec& op, const std::vector<FieldValue>& fields, const char* name) {
  const int i = op.field_index(name);
  const auto* r = i >= 0 ? std::get_if<Ref>(&fields[i]) : nullptr;
  if (!r) throw Error(std::string("internal: tracing operation without a reference '") + name + "'");
  return r->slot;
}

const Definition& definition_at(const DefinitionOf& definition_of, int slot) {
  const Definition* d = definition_of(slot);
  if (!d || !d->op) throw Undefined("an object it traces is not in the construction any more");
  return *d;
}

bool runs_by_angle(const Definition& d) {
  const FieldSpec* f = d.op->field("angle");
  return f && f->type == FieldType::Number;
}

/// The objects from `driver` to `traced` that depend on the driver, ascending
/// (empty if `traced` does not depend on it).
std::vector<int> path_between(int driver, int traced, const DefinitionOf& definition_of) {
  if (traced < driver) return {};
  // Ancestors of `traced` created after the driver (earlier ones cannot depend on it).
  std::vector<int> ancestors{traced}, stack{traced};
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    for (int in : definition_at(definition_of, s).inputs)
      if (in >= driver && std::find(ancestors.begin(), ancestors.end(), in) == ancestors.end()) {
        ancestors.push_back(in);
        stack.push_back(in);
      }
  }
  std::sort(ancestors.begin(), ancestors.end());
  if (ancestors.front() != driver) return {};
  std::vector<int> path{driver};
  for (int s : ancestors) {
    if (s == driver) continue;
    const auto& inputs = definition_at(definition_of, s).inputs;
    if (std::any_of(inputs.begin(), inputs.end(),
                    [&](int in) { return std::binary_search(path.begin(), path.end(), in); }))
      path.push_back(s);
  }
  return path;
}

}  // namespace

DriverRun driver_run(const Definition& driver, const Value* driver_object, const std::string& id) {
  DriverRun run;
  if (driver.op->name == "point_on") {
    if (!driver_object) throw Undefined("the object that the driver '" + id + "' runs on is undefined");
    CurvePtr c = as_curve(*driver_object);
    if (!c)
      throw InputRejected("the driver '" + id +
                          "' is glued to a surface: a locus needs a driver with one parameter "
                          "(a point glued to a curve, or an object with an angle)");
    run.field = "t";
    if (!c->is_unbounded()) run.natural_range = std::pair{c->first_parameter(), c->last_parameter()};
    run.periodic = c->is_periodic();
    return run;
  }
  if (runs_by_angle(driver)) {
    run.field = "angle";
    return run;
  }
  throw InputRejected("the driver '" + id + "' is a " + driver.op->name +
                      ": a locus is driven by a point glued to a curve (point_on) or by an "
                      "object with an angle (helix, helical_sweep, revolve)");
}

bool is_tracing(const OperationSpec& op) {
  const FieldSpec* f = op.field("support");
  return f && f->type == FieldType::RefList && op.field("driver");
}

void fill_support(Definition& def, const DefinitionOf& definition_of) {
  const OperationSpec& op = *def.op;
  if (!is_tracing(op)) return;
  const char* traced_field = op.fields.front().name.c_str();
  const int driver = ref_slot(op, def.fields, "driver"), traced = ref_slot(op, def.fields, traced_field);
  const Definition& d = definition_at(definition_of, driver);
  if (d.op->name != "point_on" && !runs_by_angle(d))
    throw CommandError("the driver '" + d.id + "' is a " + d.op->name +
                       ": a locus is driven by a point glued to a curve (point_on) or by an "
                       "object with an angle (helix, helical_sweep, revolve)");
  const std::vector<int> path = path_between(driver, traced, definition_of);
  if (path.empty())
    throw CommandError("'" + definition_at(definition_of, traced).id + "' does not depend on '" +
                       d.id + "': it stays where it is while '" + d.id +
                       "' runs, so it traces nothing");
  std::vector<int> slots = path;
  for (int s : path)
    for (int in : definition_at(definition_of, s).inputs) slots.push_back(in);
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  std::vector<Ref> support;
  for (int s : slots) support.push_back(Ref{s});
  // A command written back from a construction repeats its support; any
  // other list would make the object read what it does not depend on.
  FieldValue& field = def.fields[op.field_index("support")];
  if (const auto* given = std::get_if<std::vector<Ref>>(&field); given && *given != support)
    throw CommandError("field 'support' is computed by the kernel (every object the '" + op.name +
                       "' reads); leave it out");
  field = std::move(support);
  def.inputs = slots;  // the referenced slots: support holds every other reference
}

DriverTrace::DriverTrace(const BuildInputs& in, const char* traced_field) : in_(in) {
  const DefinitionOf definition_of = [&in](int slot) { return in.definition_of(slot); };
  const int driver = ref_slot(in.op(), in.fields(), "driver");
  const int traced = ref_slot(in.op(), in.fields(), traced_field);
  path_ = path_between(driver, traced, definition_of);
  if (path_.empty()) throw Undefined("the traced object does not depend on the driver any more");
  for (int s : path_) definitions_.push_back(&definition_at(definition_of, s));
  driver_ = *definitions_.front();
  const Value* object = nullptr;
  if (driver_.op->name == "point_on") object = in.value_of(ref_slot(*driver_.op, driver_.fields, "object"));
  run_ = driver_run(driver_, object, driver_.id);
  scratch_.resize(path_.size());
  previous_.resize(path_.size());
  for (std::size_t i = 0; i < path_.size(); ++i)
    if (const Value* v = in.value_of(path_[i])) previous_[i] = *v;
  const OperationSpec& dop = *driver_.op;
  const FieldValue& now = driver_.fields[dop.field_index(run_.field)];
  if (const double* x = std::get_if<double>(&now)) current_ = *x;
  else if (run_.field == "t" && object && previous_.front())
    current_ = as_curve(*object)->nearest_parameter(std::get<PointValue>(*previous_.front()).point);
  else if (const double* d = std::get_if<double>(&dop.field(run_.field)->default_value)) current_ = *d;
}

std::optional<Value> DriverTrace::at(double s, std::string* reason) {
  const OperationSpec& dop = *driver_.op;
  driver_.fields[dop.field_index(run_.field)] = s;
  if (run_.field == "t") {
    driver_.fields[dop.field_index("near")] = std::monostate{};
    driver_.fields[dop.field_index("uv")] = std::monostate{};
  }
  std::size_t done = 0;  // path objects evaluated at s so far
  const auto resolve = [this, &done](int slot) -> const Value* {
    const auto it = std::lower_bound(path_.begin(), path_.end(), slot);
    if (it != path_.end() && *it == slot) {
      const auto i = static_cast<std::size_t>(it - path_.begin());
      return i < done && scratch_[i] ? &*scratch_[i] : nullptr;
    }
    return in_.value_of(slot);
  };
  const auto id_of = [this](int slot) { return in_.id_of(slot); };
  std::string why;
  const std::vector<std::optional<Value>>* nearest = nullptr;
  if (!samples_.empty()) {
    auto it = samples_.lower_bound(s);
    if (it == samples_.end() || (it != samples_.begin() && s - std::prev(it)->first < it->first - s)) --it;
    nearest = &it->second;
  }
  for (std::size_t i = 0; i < path_.size(); ++i) {
    const Definition& def = i == 0 ? driver_ : *definitions_[i];
    const std::optional<Value>& before = nearest && (*nearest)[i] ? (*nearest)[i] : previous_[i];
    BuildInputs inputs(*def.op, def.fields, resolve, id_of, before ? &*before : nullptr);
    if (is_tracing(*def.op)) inputs.set_definitions([this](int slot) { return in_.definition_of(slot); });
    Evaluation e;
    try {
      build_evaluation(def, inputs, e);
    } catch (const InputRejected& x) {
      e.reason = x.what();
    }
    if (!e.value && why.empty()) why = "'" + def.id + "' is undefined there (" + e.reason + ")";
    scratch_[i] = std::move(e.value);
    done = i + 1;
  }
  samples_[s] = scratch_;
  if (!scratch_.back() && reason) *reason = why;
  return scratch_.back();
}

}  // namespace c3d::ops
