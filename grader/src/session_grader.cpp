// Grading one session: replay it through core's Replayer (samples-only
// sessions through the interaction layer), then judge every task on the
// student's final construction in the given position, in every trial and at
// the states sampled along the student's drags of given points.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "c3d/core/interaction/sample_replay.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"
#include "c3d/core/state_hash.h"
#include "c3d/grader/grading.h"
#include "c3d/grader/value_match.h"
#include "diagnosis.h"

namespace c3d::grader {

namespace {

constexpr std::size_t kMaxDiagnosed = 6;  // candidates compared with the confusions, closest first
constexpr std::uintmax_t kMaxSessionFileBytes = std::uintmax_t{512} << 20;

/// A session beyond the grader's bounds, or one whose replay diverged.
class SessionRejected : public Error {
 public:
  using Error::Error;
};

/// The construction at a state along a drag of a given point.
struct DragState {
  double t = 0;
  int64_t seq = 0;
  std::string moved;
  GivenPositions positions;
  std::map<std::string, std::optional<Value>, std::less<>> values;  // the student's objects then
};

/// Keeps at most `cap` states spread over the whole session: when full, every
/// other one is dropped and only every second later state is kept.
class DragSampler {
 public:
  explicit DragSampler(int cap) : cap_(std::max(cap, 2)) {}
  bool wants() { return (count_++ % stride_) == 0; }
  void add(DragState s) {
    states_.push_back(std::move(s));
    if (static_cast<int>(states_.size()) > cap_) {
      std::vector<DragState> kept;
      for (std::size_t i = 0; i < states_.size(); i += 2) kept.push_back(std::move(states_[i]));
      states_ = std::move(kept);
      stride_ *= 2;
    }
  }
  const std::vector<DragState>& states() const { return states_; }

 private:
  int cap_;
  uint64_t count_ = 0, stride_ = 1;
  std::vector<DragState> states_;
};

nlohmann::json without_attributes(nlohmann::json c) {
  if (c.is_object()) {
    c.erase("user");
    c.erase("layer");
    c.erase("visible");
  }
  return c;
}


struct Candidate {
  std::string id;
  std::optional<Value> value;  // in the given position
  std::string reason;          // undefined
  MatchResult given;
  int trials_held = 0;
  int drag_states = 0, drag_held = 0;
  std::optional<DragFailure> drag_failure;
};

/// Whether a candidate holds in every trial and along every drag.
bool holds_all(const Candidate& c, int trials) { return c.trials_held == trials && c.drag_held == c.drag_states; }

/// The candidate a task is judged by: the first matching one that holds
/// everywhere, else the matching one that holds most often, else the closest.
const Candidate& judged_candidate(const std::vector<Candidate>& cands, int trials) {
  const Candidate* judged = nullptr;
  for (const auto& c : cands)
    if (c.given.matches && holds_all(c, trials)) return c;
  for (const auto& c : cands)
    if (c.given.matches && (!judged || c.trials_held + c.drag_held > judged->trials_held + judged->drag_held))
      judged = &c;
  if (judged) return *judged;
  for (const auto& c : cands)
    if (!judged || c.given.score < judged->given.score) judged = &c;
  return *judged;
}

/// The object the student most likely meant when none matches: the first
/// candidate (closest first, at most kMaxDiagnosed) whose value is a known
/// confusion, with the confusion's note; nullptr when none is.
std::pair<const Candidate*, std::string> known_confusion(const Exercise& ex, const Task& task,
                                                         const std::vector<Candidate>& cands) {
  std::vector<const Candidate*> order;
  for (const auto& c : cands) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(),
                   [](const Candidate* a, const Candidate* b) { return a->given.score < b->given.score; });
  for (std::size_t k = 0; k < order.size() && k < kMaxDiagnosed; ++k) {
    if (!order[k]->value) continue;
    std::string note = task.has_expect() ? diagnose_confusion(ex, task, *order[k]->value)
                                         : diagnose_fields_confusion(task, *order[k]->value);
    if (!note.empty()) return {order[k], std::move(note)};
  }
  return {nullptr, ""};
}

/// The note of a wrong object that is no known confusion: how it is off.
std::string mismatch_note(const Candidate& c) {
  std::ostringstream note;
  note.precision(4);
  if (!c.given.mismatch.empty()) note << c.given.mismatch;
  else note << "none of the known confusions; its " << c.given.worst_field << " is off by " << c.given.error;
  return note.str();
}

std::string positions_note(const Exercise& ex) {
  std::string s;
  for (std::size_t i = 0; i < ex.vary.size(); ++i) {
    if (i) s += i + 1 == ex.vary.size() ? " and " : ", ";
    s += ex.vary[i].id;
  }
  return s.empty() ? "the given objects" : s;
}

/// Why an object that matches where it stands is static: a trial or a drag
/// state in which it does not.
std::string static_note(const Exercise& ex, const Candidate& c, int trials) {
  std::ostringstream note;
  if (c.trials_held < trials) {
    note << "placed, not constructed: it matches in the given position but not when " << positions_note(ex)
         << (ex.vary.size() == 1 ? " moves" : " move") << " (held " << c.trials_held << " of " << trials << " trials)";
  } else {
    note << "right only at the end: it did not match at " << (c.drag_states - c.drag_held) << " of " << c.drag_states
         << " states along the drag of " << c.drag_failure->moved << " (first at t = " << c.drag_failure->t
         << " s, command " << c.drag_failure->seq << ")";
  }
  return note.str();
}

class SessionGrader {
 public:
  SessionGrader(const PreparedExercise& prep, const GradeLimits& limits, SessionResult& r)
      : prep_(prep), ex_(prep.exercise), limits_(limits), r_(r), sampler_(limits.max_drag_states),
        c_(std::make_shared<Construction>()) {
    for (const auto& id : ex_.given_ids) to_session_[id] = id;
    for (const auto& [id, p] : prep_.given_positions) movable_.push_back(id);
  }

  void replay(const journal::JournalReader& reader) {
    if (reader.record_count() > limits_.max_records)
      throw SessionRejected("the session has " + std::to_string(reader.record_count()) +
                            " records, more than the grader's bound of " + std::to_string(limits_.max_records));
    std::size_t commands = 0, samples = 0;
    reader.for_each(0, [&](std::size_t, const journal::Record& rec) {
      if (std::holds_alternative<journal::CommandRecord>(rec)) ++commands;
      else if (std::holds_alternative<journal::Sample>(rec)) ++samples;
      return true;
    });
    if (commands > limits_.max_commands)
      throw SessionRejected("the session has " + std::to_string(commands) + " commands, more than the grader's bound of " +
                            std::to_string(limits_.max_commands));
    // Verifying every command's hash costs a hash of the whole construction
    // per command (quadratic in the session); the hash after the last command
    // covers the state that is graded, so that one is compared.
    if (commands == 0 && samples > 0) {
      // A session of samples only: the interaction layer derives the commands.
      r_.warnings.push_back("a session of tracker samples only: its commands were derived by the interaction layer");
      interaction::SampleReplayOptions options;
      options.interaction = interaction::recorded_interaction_options(reader.header());
      options.interaction.record_hashes = false;
      interaction::SampleReplaySinks sinks;
      sinks.sample = [&](const journal::Sample&) { charge(1); };
      sinks.command = [&](const interaction::DerivedCommand& d) { on_command(d.record, d.outcome); };
      sinks.event = [&](const journal::EventRecord& e) { activity_.add_event(e); };
      const interaction::SampleReplayResult res = interaction::replay_samples(reader, *c_, options, sinks);
      r_.records = res.samples;
      for (const auto& w : res.warnings) r_.warnings.push_back(w);
      for (const auto& id : ex_.given_ids) given_ids_.insert(session_id(id));
      return;
    }
    journal::ReplayOptions options;
    options.verify = false;
    journal::Replayer replayer(reader, *c_, options);
    replayer.set_event_sink([&](const journal::EventRecord& e) { activity_.add_event(e); });
    replayer.set_command_sink([&](const journal::CommandRecord& rec, const CommandOutcome& outcome) {
      on_command(rec, outcome);
      last_hash_ = rec.hash;
      last_seq_ = rec.seq;
    });
    const journal::ReplayResult& res = replayer.advance();
    r_.records = res.records;
    if (res.divergence) throw SessionRejected(res.divergence->describe());
    if (last_hash_) {
      charge(c_->size());
      if (state_hash(*c_) != *last_hash_)
        throw SessionRejected("the state after the last command (seq " + std::to_string(last_seq_) +
                              ") does not have the hash recorded with it: the session was edited, or recorded by "
                              "another build of c3d");
    }
    for (const auto& id : ex_.given_ids) given_ids_.insert(session_id(id));
  }

  /// The session's id of a given object: a session recorded with pen and
  /// PIP names objects itself (obj1, ...); the given commands come first, so
  /// the i-th object the session makes is the i-th given one.
  const std::string& session_id(const std::string& exercise_id) const {
    auto it = to_session_.find(exercise_id);
    return it == to_session_.end() ? exercise_id : it->second;
  }
  GivenPositions to_session_ids(const GivenPositions& p) const {
    GivenPositions out;
    for (const auto& [id, pos] : p) out.emplace_back(session_id(id), pos);
    return out;
  }

  void grade() {
    for (const auto& id : place_given(*c_, to_session_ids(prep_.given_positions)))
      r_.warnings.push_back("the given point '" + id + "' is no longer in the session (deleted or replaced)");
    charge(c_->size());
    std::vector<std::vector<Candidate>> candidates(ex_.tasks.size());
    for (std::size_t i = 0; i < ex_.tasks.size(); ++i) candidates[i] = find_candidates(ex_.tasks[i], prep_.given_references[i]);
    run_trials(candidates);
    run_drag_states(candidates);
    place_given(*c_, to_session_ids(prep_.given_positions));
    for (std::size_t i = 0; i < ex_.tasks.size(); ++i) r_.tasks.push_back(judge(i, candidates[i]));
    for (const auto& t : r_.tasks) r_.score += t.earned;
    r_.process = process();
    r_.graded = true;
  }

  std::shared_ptr<Construction> construction() const { return c_; }

 private:
  void charge(uint64_t units) {
    r_.work += units;
    if (r_.work > limits_.max_work)
      throw SessionRejected("grading the session needs more than the grader's bound of " +
                            std::to_string(limits_.max_work) + " work units (commands and recomputations)");
  }

  /// When each task's object was made and defined, from the times the replay noted.
  ProcessMetrics process() const {
    ProcessMetrics p;
    p.users = activity_.users();
    const std::size_t given = ex_.given.size();
    p.start = command_t_.size() > given ? command_t_[given] : command_t_.empty() ? 0 : command_t_.back();
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < r_.tasks.size(); ++i) {
      const TaskResult& t = r_.tasks[i];
      TaskProcess tp;
      tp.task = t.name;
      if (auto it = made_t_.find(t.object_id); !t.object_id.empty() && it != made_t_.end()) {
        tp.made_t = it->second;
        order.push_back(i);
      }
      if (t.status == TaskStatus::Correct)
        if (auto it = defined_t_.find(t.object_id); it != defined_t_.end()) {
          tp.correct_t = it->second;
          tp.time_to_correct = it->second - p.start;
        }
      p.tasks.push_back(std::move(tp));
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return *p.tasks[a].made_t < *p.tasks[b].made_t; });
    double previous = p.start;
    bool first = true;
    for (std::size_t i : order) {
      TaskProcess& tp = p.tasks[i];
      tp.time_on_task = std::max(0.0, *tp.made_t - previous);
      for (std::size_t k = given; k < command_t_.size(); ++k)
        tp.commands += (first ? command_t_[k] >= previous : command_t_[k] > previous) && command_t_[k] <= *tp.made_t;
      previous = std::max(previous, *tp.made_t);
      first = false;
    }
    return p;
  }

  void on_command(const journal::CommandRecord& rec, const CommandOutcome& outcome) {
    activity_.add_command(rec);
    command_t_.push_back(rec.t);
    ++r_.commands;
    charge(1 + outcome.ids.size());
    if (r_.commands > limits_.max_commands) throw SessionRejected("too many commands");
    if (c_->size() > limits_.max_objects)
      throw SessionRejected("the session makes more than " + std::to_string(limits_.max_objects) +
                            " objects, the grader's bound");
    const nlohmann::json command(rec.command);
    const std::size_t index = r_.commands - 1;
    const std::string op = command.value("op", "");
    const bool creates = !outcome.id.empty() && !is_editing_op(op);
    if (creates && created_ < ex_.given_ids.size()) {
      to_session_[ex_.given_ids[created_]] = outcome.id;
      from_session_[outcome.id] = ex_.given_ids[created_];
    }
    created_ += creates;
    const bool same_given = index >= ex_.given.size() ||
                            without_attributes(command) == without_attributes(ex_.given[index]) ||
                            (creates && created_ <= ex_.given_ids.size() && outcome.id != ex_.given_ids[created_ - 1] &&
                             op == ex_.given[index].value("op", ""));
    if (!same_given && !given_mismatch_) {
      given_mismatch_ = true;
      r_.warnings.push_back("command " + std::to_string(index + 1) +
                            " differs from the exercise's given command: the session may not have been made for this exercise");
    }
    if (!outcome.id.empty() && !is_editing_op(op)) {
      // A user tool's command makes every object of its application.
      for (const auto& id : outcome.ids) {
        made_by_[id] = rec.command;
        made_t_[id] = defined_t_[id] = rec.t;
      }
    }
    if (index >= ex_.given.size() &&
        std::find(ex_.forbidden_ops.begin(), ex_.forbidden_ops.end(), op) != ex_.forbidden_ops.end())
      r_.forbidden.push_back("command " + std::to_string(index + 1) + " uses '" + op +
                             "', which this exercise forbids");
    if (op == "set" && !outcome.id.empty()) defined_t_[outcome.id] = rec.t;
    if (op == "move" && command.contains("id") && command["id"].is_string()) {
      auto it = from_session_.find(command["id"].get<std::string>());
      if (it != from_session_.end() && std::find(movable_.begin(), movable_.end(), it->second) != movable_.end() &&
          sampler_.wants())
        capture(rec, it->second);
    }
  }

  void capture(const journal::CommandRecord& rec, const std::string& moved) {
    DragState s;
    s.t = rec.t;
    s.seq = rec.seq;
    s.moved = moved;
    for (const auto& id : movable_) {
      auto o = c_->find(session_id(id));
      if (o && o->evaluation.defined())
        if (const auto* p = std::get_if<PointValue>(&*o->evaluation.value)) s.positions.emplace_back(id, p->point);
    }
    for (const auto& o : c_->objects()) {
      if (from_session_.count(o.definition.id)) continue;
      s.values.emplace(o.definition.id, o.evaluation.value);
    }
    charge(c_->size());
    sampler_.add(std::move(s));
  }

  std::vector<Candidate> find_candidates(const Task& task, const std::optional<Value>& reference) {
    std::vector<Candidate> out;
    for (const auto& o : c_->objects()) {
      if (given_ids_.count(o.definition.id) || o.evaluation.kind != task.kind) continue;
      Candidate cand;
      cand.id = o.definition.id;
      cand.value = o.evaluation.value;
      cand.reason = o.evaluation.reason;
      if (cand.value) {
        cand.given = task.has_expect() ? match_values(*cand.value, *reference, task.tolerance)
                                       : match_fields(*cand.value, task.kind, task.fields, task.tolerance);
      } else {
        cand.given.mismatch = "undefined: " + cand.reason;
      }
      out.push_back(std::move(cand));
    }
    return out;
  }

  void run_trials(std::vector<std::vector<Candidate>>& candidates) {
    bool any = false;
    for (std::size_t i = 0; i < ex_.tasks.size(); ++i)
      for (const auto& cand : candidates[i]) any |= ex_.tasks[i].has_expect() && cand.given.matches;
    if (!any) return;
    for (const Trial& trial : prep_.trials) {
      place_given(*c_, to_session_ids(trial.positions));
      charge(c_->size());
      for (std::size_t i = 0; i < ex_.tasks.size(); ++i) {
        const Task& task = ex_.tasks[i];
        if (!task.has_expect() || !trial.references[i]) continue;
        for (auto& cand : candidates[i]) {
          if (!cand.given.matches) continue;
          auto o = c_->find(cand.id);
          if (o && o->evaluation.defined() &&
              match_values(*o->evaluation.value, *trial.references[i], task.tolerance).matches)
            ++cand.trials_held;
        }
      }
    }
  }

  void run_drag_states(std::vector<std::vector<Candidate>>& candidates) {
    if (sampler_.states().empty()) return;
    bool any = false;
    for (std::size_t i = 0; i < ex_.tasks.size(); ++i)
      for (const auto& cand : candidates[i]) any |= ex_.tasks[i].has_expect() && cand.given.matches;
    if (!any) return;
    ReferenceScene scene(ex_);
    for (const DragState& s : sampler_.states()) {
      scene.place(s.positions);
      charge(scene.construction().size());
      for (std::size_t i = 0; i < ex_.tasks.size(); ++i) {
        const Task& task = ex_.tasks[i];
        if (!task.has_expect()) continue;
        const auto ref = scene.reference(task);
        if (!ref) continue;
        for (auto& cand : candidates[i]) {
          if (!cand.given.matches) continue;
          auto it = s.values.find(cand.id);
          if (it == s.values.end()) continue;  // not made yet at that state
          ++cand.drag_states;
          if (it->second && match_values(*it->second, *ref, task.tolerance).matches) ++cand.drag_held;
          else if (!cand.drag_failure) cand.drag_failure = DragFailure{s.t, s.seq, s.moved};
        }
      }
    }
  }

  int trials_for(std::size_t task) const {
    if (!ex_.tasks[task].has_expect()) return 0;
    int n = 0;
    for (const Trial& t : prep_.trials) n += t.references[task].has_value();
    return n;
  }

  /// A task's result from its candidates: correct when one matches in the
  /// given position, in every trial and along every drag; static when one
  /// matches only where it stands; else wrong, with the likeliest confusion.
  TaskResult judge(std::size_t index, const std::vector<Candidate>& cands) {
    const Task& task = ex_.tasks[index];
    TaskResult t;
    t.name = task.name;
    t.points = task.points;
    t.trials = trials_for(index);
    if (cands.empty()) {
      t.status = TaskStatus::Missing;
      t.note = "no " + std::string(kind_name(task.kind)) + " among the student's objects";
      return t;
    }
    const Candidate& judged = judged_candidate(cands, t.trials);
    describe_candidate(t, judged);
    t.trials_held = judged.given.matches ? judged.trials_held : 0;
    t.drag_states = judged.drag_states;
    t.drag_held = judged.drag_held;
    t.drag_failure = judged.drag_failure;
    if (judged.given.matches && holds_all(judged, t.trials)) {
      t.status = TaskStatus::Correct;
      t.earned = task.points;
    } else if (judged.given.matches) {
      t.status = TaskStatus::Static;
      t.note = static_note(ex_, judged, t.trials);
    } else {
      t.status = TaskStatus::Wrong;
      auto [meant, note] = known_confusion(ex_, task, cands);
      describe_candidate(t, meant ? *meant : judged);
      if (meant) {
        t.note = std::move(note);
      } else if (!judged.value) {
        t.note = "the closest object is undefined: " + judged.reason;
        t.error = 0;
      } else {
        t.note = mismatch_note(judged);
      }
    }
    return t;
  }

  /// The object a result is about: its id, the command that made it, its error.
  void describe_candidate(TaskResult& t, const Candidate& c) const {
    t.object_id = c.id;
    t.command = nullptr;
    if (auto it = made_by_.find(c.id); it != made_by_.end()) t.command = it->second;
    t.error = c.given.error;
    t.field = c.given.worst_field;
  }

  const PreparedExercise& prep_;
  const Exercise& ex_;
  const GradeLimits& limits_;
  SessionResult& r_;
  DragSampler sampler_;
  std::shared_ptr<Construction> c_;
  std::set<std::string, std::less<>> given_ids_;
  std::vector<std::string> movable_;
  std::map<std::string, nlohmann::ordered_json, std::less<>> made_by_;
  bool given_mismatch_ = false;
  std::size_t created_ = 0;
  std::optional<std::string> last_hash_;  // recorded after the last command
  int64_t last_seq_ = 0;  // objects the session's commands made so far
  std::map<std::string, std::string, std::less<>> to_session_, from_session_;
  journal::ActivityCounter activity_;
  std::vector<double> command_t_;  // the time of every command, in order
  std::map<std::string, double, std::less<>> made_t_, defined_t_;  // by object: when made, when last defined
};

}  // namespace

namespace {

/// Grades `reader` into `r` (student and path set); never throws.
void grade_into(const PreparedExercise& prep, const journal::JournalReader& reader, const GradeLimits& limits,
                SessionResult& r, std::shared_ptr<Construction>* final_state) {
  r.max_score = prep.exercise.max_score();
  try {
    const auto header = reader.header();
    if (auto it = header.fields.find("student"); it != header.fields.end() && it->is_string() && !it->get<std::string>().empty())
      r.student = it->get<std::string>();
    if (auto it = header.fields.find("exercise"); it != header.fields.end() && it->is_string() &&
                                                  it->get<std::string>() != prep.exercise.id)
      r.warnings.push_back("the session was recorded for exercise '" + it->get<std::string>() + "'");
    SessionGrader grader(prep, limits, r);
    grader.replay(reader);
    grader.grade();
    if (final_state) *final_state = grader.construction();
  } catch (const std::bad_alloc&) {
    r.graded = false;
    r.error = "the session needs more memory than the grader allows";
  } catch (const std::exception& e) {
    r.graded = false;
    r.error = e.what();
  }
  if (!r.graded) mark_not_graded(prep.exercise, r);
}


}  // namespace

std::string session_file_digest(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxSessionFileBytes) return "";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return sha256_hex(s.str());
}

void mark_not_graded(const Exercise& exercise, SessionResult& r) {
  r.graded = false;
  r.score = 0;
  r.tasks.clear();
  r.process = {};
  for (const Task& task : exercise.tasks) {
    TaskResult t;
    t.name = task.name;
    t.points = task.points;
    t.status = TaskStatus::Missing;
    t.note = "the session could not be graded: " + r.error;
    r.tasks.push_back(std::move(t));
  }
}

SessionResult grade_journal(const PreparedExercise& prep, const journal::JournalReader& reader,
                            const std::string& student, const GradeLimits& limits,
                            std::shared_ptr<Construction>* final_state) {
  SessionResult r;
  r.student = student;
  grade_into(prep, reader, limits, r, final_state);
  return r;
}

SessionResult grade_session(const PreparedExercise& prep, const std::string& path, const GradeLimits& limits,
                            std::shared_ptr<Construction>* final_state) {
  SessionResult r;
  r.path = path;
  r.student = std::filesystem::path(path).stem().string();
  std::unique_ptr<journal::JournalReader> reader;
  try {
    r.session_digest = session_file_digest(path);
    reader = journal::open_journal_reader(path);
  } catch (const std::exception& e) {
    r.max_score = prep.exercise.max_score();
    r.error = e.what();
    mark_not_graded(prep.exercise, r);
    return r;
  }
  grade_into(prep, *reader, limits, r, final_state);
  return r;
}

}  // namespace c3d::grader
