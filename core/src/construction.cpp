#include "c3d/core/construction.h"

#include <algorithm>

#include "c3d/core/build_inputs.h"
#include "c3d/core/errors.h"
#include "build_evaluation.h"
#include "command_parser.h"
#include "ops/driver_trace.h"
#include "user_tool_capture.h"

namespace c3d {

namespace {

const nlohmann::json& required_key(const nlohmann::json& c, const char* key, const char* op) {
  auto it = c.find(key);
  if (it == c.end()) throw CommandError(std::string("missing field '") + key + "' (op '" + op + "')");
  return *it;
}

void reject_unknown_keys(const nlohmann::json& c, std::initializer_list<const char*> allowed,
                         const char* op) {
  for (auto it = c.begin(); it != c.end(); ++it)
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* k) { return it.key() == k; }))
      throw CommandError("unknown field '" + it.key() + "' for op '" + op + "'");
}

}  // namespace

Construction::Construction(const OperationRegistry& registry) : registry_(registry) {}
Construction::~Construction() = default;

const std::string& Construction::id_of_slot(int slot) const { return slot_ids_.at(slot); }

std::vector<ObjectView> Construction::objects() const {
  std::vector<ObjectView> out;
  out.reserve(live_count_);
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].definition)
      out.push_back({static_cast<int>(i), *slots_[i].definition, *slots_[i].evaluation});
  return out;
}

std::optional<ObjectView> Construction::find(std::string_view id) const {
  auto it = live_ids_.find(id);
  if (it == live_ids_.end()) return std::nullopt;
  const Slot& s = slots_[it->second];
  return ObjectView{it->second, *s.definition, *s.evaluation};
}

bool is_editing_op(std::string_view op) {
  return op == "move" || op == "set" || op == "delete" || op == "undo" || op == "redo";
}

CommandOutcome Construction::apply(const nlohmann::json& command) {
  if (!command.is_object()) throw CommandError("a command must be a JSON object");
  auto op_it = command.find("op");
  if (op_it == command.end()) throw CommandError("the command has no \"op\"");
  if (!op_it->is_string()) throw CommandError("\"op\" must be a string");
  const std::string op = op_it->get<std::string>();
  if (op == "move") return move(command);
  if (op == "set") return set(command);
  if (op == "delete") return erase(command);
  if (op == "undo" || op == "redo") {
    reject_unknown_keys(command, {"op", "user"}, op.c_str());
    return op == "undo" ? undo() : redo();
  }
  if (op == "define_tool") return define_tool(command);
  const OperationSpec* spec = registry_.find(op);
  if (!spec) {
    if (const UserTool* tool = find_tool(op)) return apply_tool(command, *tool);
    throw CommandError("unknown op '" + op + "'");
  }
  return create(command, *spec);
}

std::shared_ptr<const Evaluation> Construction::evaluate(const Definition& def,
                                                         const Evaluation* previous) const {
  auto out = std::make_shared<Evaluation>();
  out->kind = previous ? previous->kind : def.op->result;
  for (int in : def.inputs) {
    const Slot& s = slots_[in];
    if (!s.definition) {
      out->reason = "its input '" + slot_ids_[in] + "' was deleted";
      return out;
    }
    // A locus is sampled at other positions of its driver: what it traces
    // may be undefined at the current one.
    if (!s.evaluation->defined() && !ops::is_tracing(*def.op)) {
      out->reason = "its input '" + slot_ids_[in] + "' is undefined";
      return out;
    }
  }
  BuildInputs inputs(
      *def.op, def.fields,
      [this](int slot) -> const Value* {
        const auto& e = slots_[slot].evaluation;
        return e && e->value ? &*e->value : nullptr;
      },
      [this](int slot) { return slot_ids_[slot]; },
      previous && previous->value ? &*previous->value : nullptr);
  if (ops::is_tracing(*def.op))
    inputs.set_definitions([this](int slot) { return slots_[slot].definition.get(); });
  build_evaluation(def, inputs, *out);
  return out;
}

void Construction::set_slot(int slot, const Slot& value) {
  Slot& old = slots_[slot];
  const bool was_live = old.definition != nullptr, live = value.definition != nullptr;
  const bool same_inputs = was_live && live && old.definition->inputs == value.definition->inputs;
  if (was_live && !same_inputs)
    for (int in : old.definition->inputs) {
      auto& d = dependents_[in];
      d.erase(std::lower_bound(d.begin(), d.end(), slot));
    }
  if (live && !same_inputs)
    for (int in : value.definition->inputs) {
      auto& d = dependents_[in];
      d.insert(std::lower_bound(d.begin(), d.end(), slot), slot);
    }
  // A live object keeping its id (a move, a set) leaves the id map alone.
  const bool same_id = was_live && live && old.definition->id == value.definition->id;
  if (was_live && !same_id) {
    live_ids_.erase(old.definition->id);
    --live_count_;
  }
  if (live && !same_id) {
    live_ids_[value.definition->id] = slot;
    slot_ids_[slot] = value.definition->id;
    ++live_count_;
  }
  old = value;
}

void Construction::commit(HistoryEntry entry) {
  history_.resize(cursor_);  // a new command drops the redo branch
  history_.push_back(std::move(entry));
  cursor_ = history_.size();
}

std::vector<int> Construction::dependents_closure(int root) const {
  if (visit_mark_.size() < slots_.size()) visit_mark_.resize(slots_.size(), 0);
  if (++visit_epoch_ == 0) {  // wrapped: clear marks once every 2^32 calls
    std::fill(visit_mark_.begin(), visit_mark_.end(), 0);
    visit_epoch_ = 1;
  }
  std::vector<int> out{root};
  visit_mark_[root] = visit_epoch_;
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int d : dependents_[out[i]])
      if (visit_mark_[d] != visit_epoch_) {
        visit_mark_[d] = visit_epoch_;
        out.push_back(d);
      }
  // Slots are in creation order, and an object is created after its inputs:
  // ascending slot order is a dependency order.
  std::sort(out.begin(), out.end());
  return out;
}

int Construction::slot_of(const nlohmann::json& command, const char* op) const {
  const auto& id = required_key(command, "id", op);
  if (!id.is_string()) throw CommandError("field 'id': expected a string");
  auto it = live_ids_.find(id.get<std::string>());
  if (it == live_ids_.end())
    throw CommandError("no object has the id '" + id.get<std::string>() + "'");
  return it->second;
}

CommandOutcome Construction::create(const nlohmann::json& command, const OperationSpec& op) {
  HistoryEntry entry{{}, auto_id_, auto_id_};
  int64_t auto_id = auto_id_;
  const std::string id = create_into(command, op, entry, auto_id);
  entry.auto_id_after = auto_id;
  auto_id_ = auto_id;
  commit(std::move(entry));
  return {id, {id}};
}

std::optional<ReferenceTarget> Construction::reference_target(const std::string& id) const {
  auto it = live_ids_.find(id);
  if (it == live_ids_.end()) return std::nullopt;
  const Slot& s = slots_[it->second];
  const Kind kind = s.evaluation->kind;
  const KindSet results = s.definition->op->results;
  const bool open = !s.evaluation->defined() && !results.empty();
  return ReferenceTarget{it->second, kind, open ? results : KindSet{kind}};
}

std::string Construction::create_into(const nlohmann::json& command, const OperationSpec& op,
                                      HistoryEntry& entry, int64_t& auto_id) {
  ReferenceLookup lookup = [this](const std::string& id) { return reference_target(id); };
  auto def = std::make_shared<Definition>(parse_definition(op, command, lookup));
  ops::fill_support(*def, [this](int slot) { return slots_.at(slot).definition.get(); });
  if (auto it = command.find("id"); it != command.end()) {
    if (!it->is_string()) throw CommandError("field 'id': expected a string");
    def->id = it->get<std::string>();
    if (!is_valid_id(def->id))
      throw CommandError("invalid id '" + def->id +
                         "': ids are a letter or _ followed by letters, digits or _ (at most 64)");
    if (live_ids_.count(def->id)) throw CommandError("duplicate id '" + def->id + "'");
  } else {
    do def->id = "obj" + std::to_string(++auto_id);
    while (live_ids_.count(def->id));
  }
  std::shared_ptr<const Evaluation> eval;
  try {
    eval = evaluate(*def, nullptr);
  } catch (const InputRejected& e) {
    throw CommandError(e.what());
  }
  const int slot = static_cast<int>(slots_.size());
  slots_.push_back({});
  dependents_.emplace_back();
  slot_ids_.push_back(def->id);
  const Slot after{def, eval};
  set_slot(slot, after);
  entry.changes.push_back({slot, Slot{}, after});
  return def->id;
}

void Construction::discard_created(const HistoryEntry& entry) {
  for (auto it = entry.changes.rbegin(); it != entry.changes.rend(); ++it) {
    set_slot(it->slot, Slot{});
    slots_.pop_back();
    dependents_.pop_back();
    slot_ids_.pop_back();
  }
}

void Construction::redefine(int root, std::shared_ptr<const Definition> def, HistoryEntry& entry) {
  const std::vector<int> order = dependents_closure(root);
  // Evaluate into a scratch list first: if the root's new definition is
  // rejected, nothing has changed yet.
  std::vector<SlotChange> changes;
  changes.reserve(order.size());
  {
    Slot root_after{def, nullptr};
    try {
      // Evaluate the root against current inputs (its inputs are not in `order`).
      // A changed definition (set index, ...) starts afresh; a glued or free
      // point's move keeps the branch memory of its dependents only.
      const bool same = def->fields == slots_[root].definition->fields;
      root_after.evaluation = evaluate(*def, same ? slots_[root].evaluation.get() : nullptr);
    } catch (const InputRejected& e) {
      throw CommandError(e.what());
    }
    changes.push_back({root, slots_[root], root_after});
    set_slot(root, root_after);
  }
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int s = order[i];
    Slot after = slots_[s];
    try {
      after.evaluation = evaluate(*after.definition, slots_[s].evaluation.get());
    } catch (const InputRejected& e) {
      auto undefined = std::make_shared<Evaluation>();
      undefined->kind = slots_[s].evaluation->kind;
      undefined->reason = e.what();
      after.evaluation = undefined;
    }
    changes.push_back({s, slots_[s], after});
    slots_[s].evaluation = after.evaluation;  // definition unchanged: no re-linking
  }
  entry.changes = std::move(changes);
}

bool Construction::merge_into_drag(HistoryEntry& entry) {
  if (entry.drag.empty() || cursor_ == 0 || cursor_ != history_.size()) return false;
  HistoryEntry& last = history_.back();
  if (last.drag != entry.drag || last.root != entry.root) return false;
  // Keep the state before the drag and the newest state after it, per slot.
  for (SlotChange& c : entry.changes) {
    auto it = std::find_if(last.changes.begin(), last.changes.end(),
                           [&](const SlotChange& x) { return x.slot == c.slot; });
    if (it != last.changes.end()) it->after = std::move(c.after);
    else last.changes.push_back(std::move(c));
  }
  std::sort(last.changes.begin(), last.changes.end(),
            [](const SlotChange& a, const SlotChange& b) { return a.slot < b.slot; });
  return true;
}

namespace {
/// The "drag" token of a move or set ("" when the command has none).
std::string drag_token(const nlohmann::json& command) {
  auto it = command.find("drag");
  if (it == command.end()) return {};
  if (!it->is_string() || it->get<std::string>().empty() || it->get<std::string>().size() > 64)
    throw CommandError("field 'drag': expected a non-empty string of at most 64 characters");
  return it->get<std::string>();
}
}  // namespace

CommandOutcome Construction::move(const nlohmann::json& command) {
  reject_unknown_keys(command, {"op", "id", "to", "user", "drag"}, "move");
  const std::string drag = drag_token(command);
  const int slot = slot_of(command, "move");
  const Definition& def = *slots_[slot].definition;
  if (!def.op->move)
    throw CommandError("'" + def.id + "' is a " + std::string(kind_name(slots_[slot].evaluation->kind)) +
                       " made by '" + def.op->name +
                       "'; only free and glued points can be moved");
  const auto& to = required_key(command, "to", "move");
  FieldSpec to_spec;
  to_spec.name = "to";
  to_spec.type = FieldType::Vec3;
  const Vec3 target = std::get<Vec3>(parse_field(to_spec, to, {}));
  BuildInputs inputs(
      *def.op, def.fields,
      [this](int s) -> const Value* {
        const auto& e = slots_[s].evaluation;
        return e && e->value ? &*e->value : nullptr;
      },
      [this](int s) { return slot_ids_[s]; }, nullptr);
  auto next = std::make_shared<Definition>(def);
  try {
    for (auto& [name, value] : def.op->move(inputs, target))
      next->fields[def.op->field_index(name)] = std::move(value);
  } catch (const Undefined& e) {
    throw CommandError("'" + def.id + "' cannot be moved now: " + e.what());
  }
  HistoryEntry entry{{}, auto_id_, auto_id_, drag, slot};
  redefine(slot, next, entry);
  if (!merge_into_drag(entry)) commit(std::move(entry));
  return {def.id, {def.id}};
}

CommandOutcome Construction::set(const nlohmann::json& command) {
  const int slot = slot_of(command, "set");
  const Definition& def = *slots_[slot].definition;
  auto next = std::make_shared<Definition>(def);
  static const char* const kAttributes[] = {"visible", "layer", "color", "user"};
  // Sets of one run (an animation: same token, same object) are one undo step, like a drag's moves.
  const std::string drag = drag_token(command);
  bool changed_any = false;
  for (auto it = command.begin(); it != command.end(); ++it) {
    const std::string& key = it.key();
    if (key == "op" || key == "id" || key == "drag") continue;
    changed_any = true;
    if (std::find(std::begin(kAttributes), std::end(kAttributes), key) != std::end(kAttributes))
      continue;  // parsed below
    const int i = def.op->field_index(key);
    if (i < 0 || !def.op->fields[i].settable)
      throw CommandError("'" + def.id + "' (op '" + def.op->name + "') has no settable field '" +
                         key + "'");
    next->fields[i] = parse_field(def.op->fields[i], it.value(), {});
    // Setting one alternative of a group replaces the others (a helix given
    // by height gets a parameter instead).
    for (const auto& group : def.op->one_of)
      for (const auto& alt : group)
        if (std::find(alt.begin(), alt.end(), key) != alt.end())
          for (const auto& other : group)
            if (&other != &alt)
              for (const auto& f : other) next->fields[def.op->field_index(f)] = std::monostate{};
  }
  if (!changed_any) throw CommandError("'set' needs at least one field to change");
  parse_attributes(command, next->attributes);
  check_field_presence(*def.op, next->fields);
  next->inputs = referenced_slots(next->fields);
  HistoryEntry entry{{}, auto_id_, auto_id_, drag, slot};
  redefine(slot, next, entry);
  if (!merge_into_drag(entry)) commit(std::move(entry));
  return {def.id, {def.id}};
}

CommandOutcome Construction::erase(const nlohmann::json& command) {
  reject_unknown_keys(command, {"op", "id", "user"}, "delete");
  const int slot = slot_of(command, "delete");
  const std::vector<int> doomed = dependents_closure(slot);
  HistoryEntry entry{{}, auto_id_, auto_id_};
  CommandOutcome outcome{slot_ids_[slot], {}};
  // Remove dependents first (highest slot first) so that every removal sees
  // a live list of inputs.
  for (auto it = doomed.rbegin(); it != doomed.rend(); ++it) {
    entry.changes.push_back({*it, slots_[*it], Slot{}});
    outcome.ids.push_back(slot_ids_[*it]);
    set_slot(*it, Slot{});
  }
  commit(std::move(entry));
  return outcome;
}

CommandOutcome Construction::undo() {
  if (cursor_ == 0) throw CommandError("nothing to undo");
  const HistoryEntry& e = history_[--cursor_];
  CommandOutcome outcome;
  for (auto it = e.changes.rbegin(); it != e.changes.rend(); ++it) {
    set_slot(it->slot, it->before);
    outcome.ids.push_back(slot_ids_[it->slot]);
  }
  auto_id_ = e.auto_id_before;
  return outcome;
}

CommandOutcome Construction::redo() {
  if (cursor_ == history_.size()) throw CommandError("nothing to redo");
  const HistoryEntry& e = history_[cursor_++];
  CommandOutcome outcome;
  for (const auto& c : e.changes) {
    set_slot(c.slot, c.after);
    outcome.ids.push_back(slot_ids_[c.slot]);
  }
  auto_id_ = e.auto_id_after;
  return outcome;
}

Evaluation Construction::preview(const nlohmann::json& command) const {
  if (!command.is_object() || !command.contains("op") || !command["op"].is_string())
    throw CommandError("a preview needs a creating command with \"op\"");
  const OperationSpec* spec = registry_.find(command["op"].get<std::string>());
  if (!spec && find_tool(command["op"].get<std::string>()))
    throw CommandError("the tool '" + command["op"].get<std::string>() + "' has no preview: press it to apply it");
  if (!spec) throw CommandError("unknown op '" + command["op"].get<std::string>() + "'");
  ReferenceLookup lookup = [this](const std::string& id) { return reference_target(id); };
  Definition def = parse_definition(*spec, command, lookup);
  ops::fill_support(def, [this](int slot) { return slots_.at(slot).definition.get(); });
  try {
    return *evaluate(def, nullptr);
  } catch (const InputRejected& e) {
    throw CommandError(e.what());
  }
}

}  // namespace c3d
