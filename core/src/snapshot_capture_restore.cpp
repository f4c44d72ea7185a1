#include "c3d/core/construction_snapshot.h"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "c3d/core/state_hash.h"
#include "command_parser.h"
#include "snapshot_codec.h"

// Capturing a construction into a snapshot and restoring it (the format and
// its codec: construction_snapshot.cpp, snapshot_codec.h).
//
// The provenance is read off the history: walking it from the empty
// construction, the state before each change is what the evaluation it brings
// was computed from (construction.cpp evaluates a command's objects in slot
// order, each against the slots already updated). The one thing the history
// does not keep is the evaluations between the first and the last move of a
// drag (merged into one entry), one of which an intersection following its
// branch through them was passed as its previous value.
//
// Rebuilding with the exact previous evaluation would also chain every
// version of an intersection back to its creation. So a rebuild first passes,
// as the previous value, a point on its own recorded curve (`probe`) - or
// none for surfaces and solids: the one builder that reads its previous value
// (intersect) picks the part nearest to it, which is the recorded part, and
// the others ignore it. The fingerprint decides; only if it does not match is
// the exact previous evaluation rebuilt and passed.

namespace c3d {

using json = nlohmann::json;
using namespace snapshot_codec;

namespace {

constexpr const char* kFormat = "c3d-construction-snapshot";

/// The mark of an evaluation restored by provenance and not rebuilt yet: the
/// deleter of its shared_ptr, so that every copy the construction holds
/// carries it (std::get_deleter) and no value of the evaluation itself (its
/// kind, its reason) has to double as the mark. `pending` turns false when the
/// evaluation is rebuilt in place.
struct PendingRebuild {
  bool pending = true;
  void operator()(Evaluation* e) const { delete e; }
};
/// Whether `e` is a restored evaluation whose geometry is not rebuilt yet.
bool pending_rebuild(const std::shared_ptr<const Evaluation>& e) {
  const auto* mark = std::get_deleter<PendingRebuild>(e);
  return mark && mark->pending;
}
/// What a reader of a pending evaluation sees (it is undefined until rebuilt).
constexpr const char* kPendingReason =
    "not rebuilt from the checkpoint yet (ConstructionSnapshot::materialize_all)";

}  // namespace

// ---- the restored state and its pending rebuilds ----

struct ConstructionSnapshot::Impl {
  struct Build {
    int definition;
    std::vector<int> inputs;  // evaluations of def.inputs at the time
    int previous;             // -1: none
    std::string fingerprint;
    std::optional<Vec3> probe;  // a point of the recorded curve
    bool tried_without_previous = false;
  };
  Construction* construction = nullptr;
  std::vector<std::shared_ptr<const Definition>> definitions;
  std::vector<std::shared_ptr<Evaluation>> evaluations;  // allocated at decoding, filled when rebuilt
  std::vector<std::optional<Build>> builds;              // set while pending
  std::unordered_map<const Evaluation*, std::size_t> index_of;
  std::size_t pending = 0;

  // Decoded state, installed into the construction after validation.
  std::vector<std::string> slot_ids;
  std::vector<std::pair<int, int>> slots;  // (definition, evaluation), -1 if not live
  struct Change {
    int slot, before_def, before_eval, after_def, after_eval;
  };
  struct Entry {
    std::vector<Change> changes;
    int64_t auto_id_before, auto_id_after;
    std::string drag;
    int root;
  };
  std::vector<Entry> history;
  std::vector<std::shared_ptr<const UserTool>> tools;
  std::size_t cursor = 0;
  int64_t auto_id = 0;
  std::string hash;
};

ConstructionSnapshot::ConstructionSnapshot(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConstructionSnapshot::ConstructionSnapshot(ConstructionSnapshot&&) noexcept = default;
ConstructionSnapshot& ConstructionSnapshot::operator=(ConstructionSnapshot&&) noexcept = default;
ConstructionSnapshot::~ConstructionSnapshot() = default;

std::size_t ConstructionSnapshot::pending() const { return impl_ ? impl_->pending : 0; }

// ---- capture ----

std::string ConstructionSnapshot::capture(const Construction& c) {
  std::unordered_map<const Definition*, int> def_index;
  std::vector<const Definition*> defs;
  std::unordered_map<const Evaluation*, int> eval_index;
  json evaluations = json::array();

  auto def_id = [&](const std::shared_ptr<const Definition>& d) -> int {
    if (!d) return -1;
    auto [it, inserted] = def_index.emplace(d.get(), static_cast<int>(defs.size()));
    if (inserted) {
      if (d->inputs != referenced_slots(d->fields))
        fail("'" + d->id + "' has inputs that its fields do not reference");
      defs.push_back(d.get());
    }
    return it->second;
  };
  auto eval_id = [&](const Evaluation* e) -> int {
    if (!e) return -1;
    auto it = eval_index.find(e);
    if (it == eval_index.end()) fail("the construction holds an evaluation its history did not make");
    return it->second;
  };

  // Walk the history from the empty construction: the state before each
  // change is what the evaluation it brings was computed from.
  std::vector<Construction::Slot> sim(c.slots_.size());
  auto check_state = [&] {
    for (std::size_t s = 0; s < sim.size(); ++s)
      if (sim[s].definition != c.slots_[s].definition ||
          sim[s].evaluation != c.slots_[s].evaluation)
        fail("the construction's objects do not follow from its history");
  };
  if (c.cursor_ == 0) check_state();
  json history = json::array();
  for (std::size_t k = 0; k < c.history_.size(); ++k) {
    const auto& entry = c.history_[k];
    json changes = json::array();
    for (const auto& ch : entry.changes) {
      if (ch.slot < 0 || static_cast<std::size_t>(ch.slot) >= sim.size())
        fail("a history entry names a slot that does not exist");
      auto& cur = sim[ch.slot];
      if (cur.definition != ch.before.definition || cur.evaluation != ch.before.evaluation)
        fail("a history entry does not start from the state before it");
      const int after_def = def_id(ch.after.definition);
      if (ch.after.evaluation && !eval_index.count(ch.after.evaluation.get())) {
        const Evaluation& e = *ch.after.evaluation;
        json j{{"kind", std::string(kind_name(e.kind))}};
        if (pending_rebuild(ch.after.evaluation))
          fail("the construction was restored from a checkpoint and not rebuilt; call "
               "ConstructionSnapshot::materialize_all() before capturing it");
        if (!e.defined()) {
          j["reason"] = e.reason;
        } else if (auto plain = encode_plain(*e.value)) {
          j["value"] = std::move(*plain);
        } else {
          // Which previous evaluation the kernel passed (construction.cpp):
          // none at creation or for a root whose fields changed, else the
          // slot's evaluation before the change.
          const Definition& d = *ch.after.definition;
          const Evaluation* previous = nullptr;
          if (ch.before.definition &&
              (ch.before.definition == ch.after.definition || ch.before.definition->fields == d.fields))
            previous = ch.before.evaluation.get();
          json inputs = json::array();
          for (int in : d.inputs) {
            if (!sim[in].definition || !sim[in].evaluation)
              fail("'" + d.id + "' was computed from an object that was not there");
            inputs.push_back(eval_id(sim[in].evaluation.get()));
          }
          j["definition"] = after_def;
          j["inputs"] = std::move(inputs);
          j["previous"] = eval_id(previous);
          j["fingerprint"] = fingerprint(e);
          if (const auto* cv = std::get_if<CurveValue>(&*e.value))
            j["probe"] = vec(cv->curve->point(
                0.5 * (cv->curve->first_parameter() + cv->curve->last_parameter())));
        }
        eval_index.emplace(&e, static_cast<int>(evaluations.size()));
        evaluations.push_back(std::move(j));
      }
      changes.push_back(json::array({ch.slot, def_id(ch.before.definition),
                                     eval_id(ch.before.evaluation.get()), after_def,
                                     eval_id(ch.after.evaluation.get())}));
      cur = ch.after;
    }
    history.push_back({{"changes", std::move(changes)},
                       {"auto_id_before", entry.auto_id_before},
                       {"auto_id_after", entry.auto_id_after},
                       {"drag", entry.drag},
                       {"root", entry.root}});
    if (k + 1 == c.cursor_) check_state();
  }

  json slots = json::array();
  for (const auto& s : c.slots_)
    slots.push_back(s.definition
                        ? json::array({def_id(s.definition), eval_id(s.evaluation.get())})
                        : json(nullptr));
  json definitions = json::array();
  for (const Definition* d : defs) {
    json fields = json::array();
    for (const auto& f : d->fields) fields.push_back(encode_field(f));
    const Attributes& a = d->attributes;
    definitions.push_back({{"id", d->id},
                           {"op", d->op->name},
                           {"fields", std::move(fields)},
                           {"attributes", json::array({a.user, a.layer, a.visible,
                                                       a.color ? json(*a.color) : json(nullptr)})}});
  }
  json out{{"format", kFormat},
           {"version", kSnapshotVersion},
           {"hash", state_hash(c)},
           {"slot_ids", c.slot_ids_},
           {"auto_id", c.auto_id_},
           {"cursor", c.cursor_},
           {"definitions", std::move(definitions)},
           {"evaluations", std::move(evaluations)},
           {"slots", std::move(slots)},
           {"history", std::move(history)}};
  // Written only when there are tools, so snapshots without keep their bytes.
  if (!c.tools_.empty()) {
    json tools = json::array();
    for (const auto& t : c.tools_) tools.push_back(t->to_command());
    out["tools"] = std::move(tools);
  }
  const std::string body = out.dump();
  return std::string(kFormat) + " " + std::to_string(kSnapshotVersion) + " " + sha256_hex(body) +
         "\n" + body;
}

// ---- restore ----

ConstructionSnapshot ConstructionSnapshot::restore(Construction& c, std::string_view bytes,
                                                   std::string_view expected_hash) {
  auto impl = std::make_unique<Impl>();
  impl->construction = &c;
  Impl& m = *impl;
  try {
    // The first line: format, version, digest of the rest.
    const auto eol = bytes.find('\n');
    const std::string_view first = bytes.substr(0, std::min(eol, std::size_t{200}));
    const std::string magic = std::string(kFormat) + " ";
    if (eol == std::string_view::npos || first.substr(0, magic.size()) != magic)
      fail("the state is not a construction snapshot");
    const std::string_view rest = first.substr(magic.size());
    const auto space = rest.find(' ');
    const std::string_view version_text = rest.substr(0, space);
    if (version_text != std::to_string(kSnapshotVersion))
      fail("snapshot version " + std::string(version_text.substr(0, 20)) +
           " is not supported (this build reads " + std::to_string(kSnapshotVersion) +
           "); replay the session from its start");
    const std::string_view body = bytes.substr(eol + 1);
    if (space == std::string_view::npos || rest.substr(space + 1) != sha256_hex(std::string(body)))
      fail("the state is damaged (its digest does not match)");
    json j;
    try {
      j = json::parse(body.begin(), body.end());
    } catch (const json::exception&) {
      fail("the state is not JSON");
    }
    if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
      fail("the state is not a construction snapshot");
    const int64_t version = integer(member(j, "version"));
    if (version != kSnapshotVersion)
      fail("snapshot version " + std::to_string(version) + " is not supported (this build reads " +
           std::to_string(kSnapshotVersion) + "); replay the session from its start");
    m.hash = text(member(j, "hash"));
    if (!expected_hash.empty() && m.hash != expected_hash)
      fail("the state is of hash " + m.hash + ", not the recorded " + std::string(expected_hash));
    for (const auto& id : array_of(member(j, "slot_ids"))) m.slot_ids.push_back(text(id));
    const std::size_t n = m.slot_ids.size();
    m.auto_id = integer(member(j, "auto_id"));
    if (auto it = j.find("tools"); it != j.end()) {
      const ToolLookup known = [&](const std::string& n) -> const UserTool* {
        for (const auto& t : m.tools)
          if (t->name == n) return t.get();
        return nullptr;
      };
      for (const auto& t : array_of(*it)) {
        try {
          m.tools.push_back(std::make_shared<UserTool>(parse_user_tool(t, c.registry(), known)));
        } catch (const CommandError& e) {
          fail(std::string("a user tool does not read back: ") + e.what());
        }
      }
    }

    for (const auto& d : array_of(member(j, "definitions"))) {
      auto def = std::make_shared<Definition>();
      def->id = text(member(d, "id"));
      const std::string& op = text(member(d, "op"));
      def->op = c.registry().find(op);
      if (!def->op) fail("unknown op '" + op + "'");
      const json& fields = array_of(member(d, "fields"), def->op->fields.size());
      for (std::size_t i = 0; i < fields.size(); ++i)
        def->fields.push_back(decode_field(fields[i], def->op->fields[i], n));
      def->inputs = referenced_slots(def->fields);
      const json& a = array_of(member(d, "attributes"), 4);
      def->attributes.user = integer(a[0]);
      def->attributes.layer = integer(a[1]);
      if (!a[2].is_boolean()) fail("expected a boolean");
      def->attributes.visible = a[2].get<bool>();
      if (!a[3].is_null()) def->attributes.color = text(a[3]);
      m.definitions.push_back(std::move(def));
    }

    const json& evals = array_of(member(j, "evaluations"));
    for (std::size_t i = 0; i < evals.size(); ++i) {
      const json& e = evals[i];
      const bool by_provenance = !e.contains("reason") && !e.contains("value");
      auto eval = by_provenance ? std::shared_ptr<Evaluation>(new Evaluation{}, PendingRebuild{})
                                : std::make_shared<Evaluation>();
      const std::string& kind = text(member(e, "kind"));
      const auto k = kind_from_name(kind);
      if (!k) fail("unknown kind '" + kind + "'");
      eval->kind = *k;
      std::optional<Impl::Build> build;
      if (e.contains("reason")) {
        eval->reason = text(e["reason"]);
      } else if (e.contains("value")) {
        eval->value = decode_plain(*k, e["value"]);
      } else {
        if (*k != Kind::Curve && *k != Kind::Surface && *k != Kind::Solid)
          fail("a " + kind + " is stored by value, not rebuilt");
        Impl::Build b;
        b.definition = index_in(member(e, "definition"), m.definitions.size(), false);
        const json& inputs =
            array_of(member(e, "inputs"), m.definitions[b.definition]->inputs.size());
        for (const auto& in : inputs) b.inputs.push_back(index_in(in, i, false));
        b.previous = index_in(member(e, "previous"), i);
        b.fingerprint = text(member(e, "fingerprint"));
        if (e.contains("probe")) b.probe = vec3(e["probe"]);
        eval->reason = kPendingReason;
        build = std::move(b);
        ++m.pending;
      }
      m.index_of.emplace(eval.get(), i);
      m.evaluations.push_back(std::move(eval));
      m.builds.push_back(std::move(build));
    }

    // A (definition, evaluation) pair placed in `slot`: both or neither, the
    // definition's id the slot's, its inputs earlier slots.
    auto pair_at = [&](int slot, const json& d, const json& e) {
      const int di = index_in(d, m.definitions.size()), ei = index_in(e, m.evaluations.size());
      if ((di < 0) != (ei < 0)) fail("an object without its evaluation");
      if (di >= 0) {
        const Definition& def = *m.definitions[di];
        if (def.id != m.slot_ids[slot]) fail("object '" + def.id + "' in the slot of another id");
        if (!def.inputs.empty() && def.inputs.back() >= slot)
          fail("'" + def.id + "' uses an object created after it");
      }
      return std::make_pair(di, ei);
    };

    const json& slots = array_of(member(j, "slots"), n);
    for (std::size_t s = 0; s < n; ++s)
      m.slots.push_back(slots[s].is_null()
                            ? std::make_pair(-1, -1)
                            : pair_at(static_cast<int>(s), array_of(slots[s], 2)[0], slots[s][1]));
    for (const auto& entry : array_of(member(j, "history"))) {
      Impl::Entry out;
      for (const auto& ch : array_of(member(entry, "changes"))) {
        array_of(ch, 5);
        const int slot = index_in(ch[0], n, false);
        const auto before = pair_at(slot, ch[1], ch[2]), after = pair_at(slot, ch[3], ch[4]);
        out.changes.push_back({slot, before.first, before.second, after.first, after.second});
      }
      out.auto_id_before = integer(member(entry, "auto_id_before"));
      out.auto_id_after = integer(member(entry, "auto_id_after"));
      out.drag = text(member(entry, "drag"));
      out.root = index_in(member(entry, "root"), n);
      m.history.push_back(std::move(out));
    }
    const int64_t cursor = integer(member(j, "cursor"));
    if (cursor < 0 || static_cast<uint64_t>(cursor) > m.history.size())
      fail("the undo position is outside the history");
    m.cursor = static_cast<std::size_t>(cursor);

    // The history must be a walk from the empty construction through the
    // current state, with unique live ids at every step.
    std::vector<std::pair<int, int>> sim(n, {-1, -1});
    std::map<std::string, int, std::less<>> live;
    auto check_state = [&] {
      if (sim != m.slots) fail("the objects do not follow from the history");
    };
    if (m.cursor == 0) check_state();
    for (std::size_t k = 0; k < m.history.size(); ++k) {
      for (const auto& ch : m.history[k].changes) {
        auto& cur = sim[ch.slot];
        if (cur != std::make_pair(ch.before_def, ch.before_eval))
          fail("history entry " + std::to_string(k) + " does not start from the state before it");
        const std::string* old_id = cur.first >= 0 ? &m.definitions[cur.first]->id : nullptr;
        const std::string* new_id = ch.after_def >= 0 ? &m.definitions[ch.after_def]->id : nullptr;
        if (!(old_id && new_id && *old_id == *new_id)) {
          if (old_id) live.erase(*old_id);
          if (new_id && !live.emplace(*new_id, ch.slot).second)
            fail("two live objects with the id '" + *new_id + "'");
        }
        cur = {ch.after_def, ch.after_eval};
      }
      if (k + 1 == m.cursor) check_state();
    }
  } catch (const SnapshotError&) {
    reset(c);
    throw;
  } catch (const std::exception& e) {
    reset(c);
    fail(std::string("unreadable state (") + e.what() + ")");
  }

  try {
    install(c, m);
    for (const auto& [d, e] : m.slots)
      if (e >= 0) materialize(c, m, static_cast<std::size_t>(e));
    const std::string restored = state_hash(c);
    if (restored != m.hash)
      fail("the restored construction's hash " + restored + " is not the captured " + m.hash);
  } catch (...) {
    reset(c);
    throw;
  }
  // Drop what only decoding needed.
  m.slots.clear();
  m.history.clear();
  m.slot_ids.clear();
  return ConstructionSnapshot(std::move(impl));
}

void ConstructionSnapshot::reset(Construction& c) {
  c.slots_.clear();
  c.dependents_.clear();
  c.slot_ids_.clear();
  c.live_ids_.clear();
  c.live_count_ = 0;
  c.history_.clear();
  c.cursor_ = 0;
  c.auto_id_ = 0;
  c.tools_.clear();
  c.visit_mark_.clear();
  c.visit_epoch_ = 0;
}

void ConstructionSnapshot::install(Construction& c, Impl& m) {
  reset(c);
  auto slot_of = [&](int d, int e) {
    return d < 0 ? Construction::Slot{} : Construction::Slot{m.definitions[d], m.evaluations[e]};
  };
  const std::size_t n = m.slot_ids.size();
  c.slots_.resize(n);
  c.dependents_.resize(n);
  c.slot_ids_ = m.slot_ids;
  for (std::size_t s = 0; s < n; ++s) {
    const auto [d, e] = m.slots[s];
    if (d < 0) continue;
    c.slots_[s] = slot_of(d, e);
    const Definition& def = *m.definitions[d];
    c.live_ids_[def.id] = static_cast<int>(s);
    ++c.live_count_;
    for (int in : def.inputs) c.dependents_[in].push_back(static_cast<int>(s));  // ascending
  }
  for (const auto& entry : m.history) {
    Construction::HistoryEntry h;
    h.auto_id_before = entry.auto_id_before;
    h.auto_id_after = entry.auto_id_after;
    h.drag = entry.drag;
    h.root = entry.root;
    for (const auto& ch : entry.changes)
      h.changes.push_back({ch.slot, slot_of(ch.before_def, ch.before_eval),
                           slot_of(ch.after_def, ch.after_eval)});
    c.history_.push_back(std::move(h));
  }
  c.cursor_ = m.cursor;
  c.auto_id_ = m.auto_id;
  c.tools_ = m.tools;
}

void ConstructionSnapshot::materialize(Construction& c, Impl& m, std::size_t eval) {
  static const auto present = std::make_shared<const Definition>();  // "the input was live"
  // Rebuilds evaluation x on its recorded inputs with `previous`; null if the
  // result is not the recorded geometry.
  auto attempt = [&](std::size_t x, const Evaluation* previous, std::string& error) {
    const Impl::Build& b = *m.builds[x];
    const Definition& def = *m.definitions[b.definition];
    // Put the inputs the evaluation had in their slots for the builder, then
    // put the current ones back.
    std::vector<std::pair<int, Construction::Slot>> saved;
    saved.reserve(def.inputs.size());
    for (std::size_t i = 0; i < def.inputs.size(); ++i) {
      const int s = def.inputs[i];
      saved.emplace_back(s, c.slots_[s]);
      // A tracing operation (locus) also reads its inputs' definitions: the
      // live one where there is one.
      const auto& live = c.slots_[s].definition;
      c.slots_[s] = Construction::Slot{live ? live : present, m.evaluations[b.inputs[i]]};
    }
    std::shared_ptr<const Evaluation> out;
    try {
      out = c.evaluate(def, previous);
      if (fingerprint(*out) != b.fingerprint) {
        error = "it does not rebuild to its recorded geometry" +
                (out->defined() ? std::string() : " (" + out->reason + ")");
        out.reset();
      }
    } catch (const std::exception& e) {
      error = std::string("it is rejected when rebuilt: ") + e.what();
    }
    for (auto it = saved.rbegin(); it != saved.rend(); ++it) c.slots_[it->first] = it->second;
    return out;
  };
  auto done = [&](std::size_t x, const std::shared_ptr<const Evaluation>& rebuilt) {
    *m.evaluations[x] = *rebuilt;  // fills the object every holder already shares
    std::get_deleter<PendingRebuild>(m.evaluations[x])->pending = false;
    m.builds[x].reset();
    --m.pending;
  };
  // Depth first over the pending inputs (all earlier evaluations). The first
  // attempt passes, as the previous value, a point of the recorded curve (see
  // the comment at the top of the file) or none: it needs no earlier version
  // of the object, so a rebuild costs its inputs, not the object's history.
  // Only if that does not give the recorded geometry is the exact previous
  // evaluation rebuilt and passed.
  std::vector<std::size_t> stack{eval};
  while (!stack.empty()) {
    const std::size_t x = stack.back();
    if (!m.builds[x]) {
      stack.pop_back();
      continue;
    }
    Impl::Build& b = *m.builds[x];
    bool waiting = false;
    for (int in : b.inputs)
      if (m.builds[in]) stack.push_back(static_cast<std::size_t>(in)), waiting = true;
    if (waiting) continue;
    std::string error;
    if (!b.tried_without_previous) {
      b.tried_without_previous = true;
      const Evaluation at_probe{Kind::Point, b.probe ? std::optional<Value>(PointValue{*b.probe}) : std::nullopt, {}};
      if (auto rebuilt = attempt(x, b.probe ? &at_probe : nullptr, error)) {
        done(x, rebuilt);
        stack.pop_back();
        continue;
      }
    }
    if (b.previous >= 0 && m.builds[b.previous]) {
      stack.push_back(static_cast<std::size_t>(b.previous));
      continue;
    }
    auto rebuilt = attempt(x, b.previous >= 0 ? m.evaluations[b.previous].get() : nullptr, error);
    if (!rebuilt) fail("'" + m.definitions[b.definition]->id + "': " + error);
    done(x, rebuilt);
    stack.pop_back();
  }
}

void ConstructionSnapshot::materialize_entry(Construction& c, Impl& m, std::size_t entry,
                                             bool befores) {
  for (const auto& ch : c.history_.at(entry).changes) {
    const Evaluation* e = (befores ? ch.before : ch.after).evaluation.get();
    if (!e) continue;
    auto it = m.index_of.find(e);
    if (it != m.index_of.end()) materialize(c, m, it->second);
  }
}

void ConstructionSnapshot::prepare(const nlohmann::json& command) {
  if (!impl_ || impl_->pending == 0 || !command.is_object()) return;
  Construction& c = *impl_->construction;
  auto op = command.find("op");
  if (op == command.end() || !op->is_string()) return;
  if (*op == "undo" && c.cursor_ > 0) materialize_entry(c, *impl_, c.cursor_ - 1, true);
  if (*op == "redo" && c.cursor_ < c.history_.size()) materialize_entry(c, *impl_, c.cursor_, false);
}

void ConstructionSnapshot::materialize_all() {
  if (!impl_) return;
  for (std::size_t i = 0; i < impl_->builds.size() && impl_->pending > 0; ++i)
    materialize(*impl_->construction, *impl_, i);
}

}  // namespace c3d
