#include "c3d/grader/gradebook.h"

#include <cmath>
#include <map>

#include "c3d/core/sqlite/sqlite_db.h"
#include "gradebook_verification.h"

namespace c3d::grader {

namespace {

constexpr int kGradebookVersion = 1;
constexpr int kApplicationId = 0x63336762;  // "c3gb"

const char* const kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS students (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE);
CREATE TABLE IF NOT EXISTS exercises (id INTEGER PRIMARY KEY, name TEXT NOT NULL, title TEXT NOT NULL,
  digest TEXT NOT NULL, max_score REAL NOT NULL, UNIQUE (name, digest));
CREATE TABLE IF NOT EXISTS gradings (id INTEGER PRIMARY KEY, exercise_id INTEGER NOT NULL REFERENCES exercises(id),
  sessions INTEGER NOT NULL, trials INTEGER NOT NULL, seed INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS attempts (id INTEGER PRIMARY KEY, grading_id INTEGER NOT NULL REFERENCES gradings(id),
  student_id INTEGER NOT NULL REFERENCES students(id), exercise_id INTEGER NOT NULL REFERENCES exercises(id),
  session TEXT NOT NULL, session_digest TEXT NOT NULL, graded INTEGER NOT NULL, error TEXT NOT NULL,
  score REAL NOT NULL, max_score REAL NOT NULL, commands INTEGER NOT NULL, work INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS task_results (attempt_id INTEGER NOT NULL REFERENCES attempts(id),
  task_index INTEGER NOT NULL, name TEXT NOT NULL, status TEXT NOT NULL, points REAL NOT NULL,
  earned REAL NOT NULL, object_id TEXT NOT NULL, command TEXT NOT NULL, error REAL, field TEXT NOT NULL,
  trials_held INTEGER NOT NULL, trials INTEGER NOT NULL, drag_states INTEGER NOT NULL,
  drag_held INTEGER NOT NULL, note TEXT NOT NULL, PRIMARY KEY (attempt_id, task_index));
CREATE TABLE IF NOT EXISTS process (attempt_id INTEGER NOT NULL REFERENCES attempts(id), user INTEGER NOT NULL,
  time_on_task REAL NOT NULL, idle_time REAL NOT NULL, commands INTEGER NOT NULL, creating INTEGER NOT NULL,
  edits INTEGER NOT NULL, undos INTEGER NOT NULL, redos INTEGER NOT NULL, drags INTEGER NOT NULL,
  drag_path REAL NOT NULL, pip_errors INTEGER NOT NULL, menu_opens INTEGER NOT NULL, menus TEXT NOT NULL,
  PRIMARY KEY (attempt_id, user));
CREATE TABLE IF NOT EXISTS task_process (attempt_id INTEGER NOT NULL REFERENCES attempts(id),
  task_index INTEGER NOT NULL, made_t REAL, correct_t REAL, time_to_correct REAL, time_on_task REAL NOT NULL,
  commands INTEGER NOT NULL, PRIMARY KEY (attempt_id, task_index));
CREATE TABLE IF NOT EXISTS checks (attempt_id INTEGER NOT NULL REFERENCES attempts(id), user INTEGER NOT NULL,
  n INTEGER NOT NULL, t REAL NOT NULL, graded INTEGER NOT NULL, done INTEGER NOT NULL, total INTEGER NOT NULL,
  PRIMARY KEY (attempt_id, user, n, t));
)sql";

[[noreturn]] void raise_gradebook_error(const std::string& message, int code) {
  throw GradebookError(message, code);
}
constexpr sql::ErrorPolicy kGradebookErrors{"the gradebook", &raise_gradebook_error};

double or_nan(const std::optional<double>& v) { return v ? *v : std::nan(""); }

/// A statement of the gradebook: binds a non-finite number (a time that never
/// came) as NULL and reads the columns the schema declares.
class Statement {
 public:
  Statement(const sql::Db& db, const char* sql) : s_(db, sql) {}
  Statement& bind(int i, const std::string& v) {
    s_.bind_text(i, v);
    return *this;
  }
  Statement& bind(int i, int64_t v) {
    s_.bind(i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    if (std::isfinite(v))
      s_.bind(i, v);
    else
      s_.bind_null(i);
    return *this;
  }
  bool step() { return s_.step(); }
  void run() { s_.run(); }
  void reset() { s_.reset(); }
  int64_t integer(int c, const char* what) const { return s_.int64(c, what); }
  double real(int c, const char* what) const { return s_.real(c, what); }
  std::string text(int c, const char* what) const { return std::string(s_.text(c, what)); }

 private:
  sql::Stmt s_;
};

int64_t id_of(sql::Db& db, const char* select, const char* insert, const std::vector<std::string>& keys,
              const std::vector<std::string>& extra) {
  {
    Statement s(db, select);
    for (std::size_t i = 0; i < keys.size(); ++i) s.bind(static_cast<int>(i + 1), keys[i]);
    if (s.step()) return s.integer(0, "an id");
  }
  Statement s(db, insert);
  int i = 1;
  for (const auto& k : keys) s.bind(i++, k);
  for (const auto& e : extra) s.bind(i++, e);
  s.run();
  return db.last_insert_rowid();
}

}  // namespace

Gradebook::Gradebook(const std::string& path) {
  try {
    db_ = std::make_unique<sql::Db>(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, kGradebookErrors);
    const int64_t id = db_->query_int("PRAGMA application_id");
    const bool empty = db_->query_int("SELECT count(*) FROM sqlite_master") == 0;
    if (!empty && id != kApplicationId) throw GradebookError(path + ": not a c3d gradebook");
    db_->exec("PRAGMA foreign_keys = ON");
    db_->exec(kSchema);
    create_verification_table(*db_);
    if (empty) {
      db_->exec("PRAGMA application_id = " + std::to_string(kApplicationId));
      db_->exec("INSERT INTO schema_version VALUES (" + std::to_string(kGradebookVersion) + ")");
    }
    Statement v(*db_, "SELECT version FROM schema_version");
    if (!v.step() || v.integer(0, "the schema version") > kGradebookVersion)
      throw GradebookError(path + ": this gradebook has a newer schema than this c3d-grade reads; use a newer c3d");
  } catch (const GradebookError& e) {
    db_.reset();
    // SQLite's failures name neither the file nor what it was for.
    if (std::string_view(e.what()).starts_with(path)) throw;
    throw GradebookError(path + ": cannot use it as a gradebook: " + e.what(), e.code());
  }
}

Gradebook::~Gradebook() = default;

int64_t Gradebook::record(const Exercise& ex, const std::vector<SessionResult>& results) {
  sql::Transaction tx(*db_, "BEGIN IMMEDIATE");
  {
    const int64_t exercise_id = id_of(*db_, "SELECT id FROM exercises WHERE name = ?1 AND digest = ?2",
                                      "INSERT INTO exercises (name, digest, title, max_score) VALUES (?1, ?2, ?3, ?4)",
                                      {ex.id, ex.source_digest}, {ex.title, std::to_string(ex.max_score())});
    Statement g(*db_, "INSERT INTO gradings (exercise_id, sessions, trials, seed) VALUES (?1, ?2, ?3, ?4)");
    g.bind(1, exercise_id).bind(2, static_cast<int64_t>(results.size())).bind(3, static_cast<int64_t>(ex.trials))
        .bind(4, static_cast<int64_t>(ex.seed)).run();
    const int64_t grading = db_->last_insert_rowid();
    Statement a(*db_, "INSERT INTO attempts (grading_id, student_id, exercise_id, session, session_digest, graded, "
                     "error, score, max_score, commands, work) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
    Statement t(*db_, "INSERT INTO task_results VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)");
    Statement pu(*db_, "INSERT INTO process VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
    Statement pt(*db_, "INSERT INTO task_process VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    Statement pc(*db_, "INSERT OR IGNORE INTO checks VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (const auto& r : results) {
      const int64_t student = id_of(*db_, "SELECT id FROM students WHERE name = ?1",
                                    "INSERT INTO students (name) VALUES (?1)", {r.student}, {});
      a.bind(1, grading).bind(2, student).bind(3, exercise_id).bind(4, r.path).bind(5, r.session_digest)
          .bind(6, static_cast<int64_t>(r.graded)).bind(7, r.error).bind(8, r.score).bind(9, r.max_score)
          .bind(10, static_cast<int64_t>(r.commands)).bind(11, static_cast<int64_t>(r.work)).run();
      const int64_t attempt = db_->last_insert_rowid();
      record_verification(*db_, attempt, r.verification);
      for (std::size_t i = 0; i < r.tasks.size(); ++i) {
        const auto& x = r.tasks[i];
        t.bind(1, attempt).bind(2, static_cast<int64_t>(i)).bind(3, x.name).bind(4, std::string(status_name(x.status)))
            .bind(5, x.points).bind(6, x.earned).bind(7, x.object_id).bind(8, x.command.is_null() ? std::string() : x.command.dump())
            .bind(9, x.error).bind(10, x.field).bind(11, static_cast<int64_t>(x.trials_held))
            .bind(12, static_cast<int64_t>(x.trials)).bind(13, static_cast<int64_t>(x.drag_states))
            .bind(14, static_cast<int64_t>(x.drag_held)).bind(15, x.note).run();
      }
      for (const auto& u : r.process.users) {
        std::string menus;
        for (const auto& m : u.menus) menus += (menus.empty() ? "" : ",") + m;
        pu.bind(1, attempt).bind(2, u.user).bind(3, u.time_on_task).bind(4, u.idle_time)
            .bind(5, static_cast<int64_t>(u.commands)).bind(6, static_cast<int64_t>(u.creating))
            .bind(7, static_cast<int64_t>(u.edits)).bind(8, static_cast<int64_t>(u.undos))
            .bind(9, static_cast<int64_t>(u.redos)).bind(10, static_cast<int64_t>(u.drags)).bind(11, u.drag_path)
            .bind(12, static_cast<int64_t>(u.pip_errors)).bind(13, static_cast<int64_t>(u.menu_opens)).bind(14, menus)
            .run();
        for (const auto& c : u.check_answers)
          pc.bind(1, attempt).bind(2, u.user).bind(3, c.n).bind(4, c.t).bind(5, static_cast<int64_t>(c.graded))
              .bind(6, c.done).bind(7, c.total).run();
      }
      for (std::size_t i = 0; i < r.process.tasks.size(); ++i) {
        const TaskProcess& x = r.process.tasks[i];
        pt.bind(1, attempt).bind(2, static_cast<int64_t>(i)).bind(3, or_nan(x.made_t)).bind(4, or_nan(x.correct_t))
            .bind(5, or_nan(x.time_to_correct)).bind(6, x.time_on_task).bind(7, static_cast<int64_t>(x.commands)).run();
      }
    }
    tx.commit();
    return grading;
  }
}

int64_t Gradebook::gradings() const {
  return db_->query_int("SELECT count(*) FROM gradings");
}

std::vector<GradebookEntry> Gradebook::overview() const {
  std::vector<GradebookEntry> out;
  Statement s(*db_, R"sql(
    SELECT st.name, e.name, e.title, a.grading_id, a.graded, a.error, a.session, a.score, a.max_score, a.id,
      (SELECT count(*) FROM attempts b JOIN exercises eb ON eb.id = b.exercise_id
         WHERE b.student_id = a.student_id AND eb.name = e.name)
    FROM attempts a JOIN students st ON st.id = a.student_id JOIN exercises e ON e.id = a.exercise_id
    WHERE a.id = (SELECT max(b.id) FROM attempts b JOIN exercises eb ON eb.id = b.exercise_id
                  WHERE b.student_id = a.student_id AND eb.name = e.name)
    ORDER BY e.name, st.name)sql");
  Statement t(*db_, "SELECT name, status, note FROM task_results WHERE attempt_id = ?1 ORDER BY task_index");
  Statement pu(*db_, "SELECT count(*), total(time_on_task), total(idle_time), total(commands), total(undos), "
                    "total(redos), total(drags), total(pip_errors) FROM process WHERE attempt_id = ?1");
  Statement pc(*db_, "SELECT n, t, graded, done, total FROM checks WHERE attempt_id = ?1 ORDER BY user, t, n");
  while (s.step()) {
    GradebookEntry g;
    g.student = s.text(0, "a student's name");
    g.exercise = s.text(1, "an exercise's name");
    g.title = s.text(2, "an exercise's title");
    g.grading = s.integer(3, "an attempt's grading");
    g.graded = s.integer(4, "an attempt's graded flag") != 0;
    g.error = s.text(5, "an attempt's error");
    g.session = s.text(6, "an attempt's session");
    g.score = s.real(7, "an attempt's score");
    g.max_score = s.real(8, "an attempt's maximum score");
    g.attempts = static_cast<int>(s.integer(10, "the number of attempts"));
    const int64_t attempt = s.integer(9, "an attempt's id");
    const StoredVerification v = verification_of(*db_, attempt);
    g.verification = v.status;
    g.verification_message = v.message;
    t.bind(1, attempt);
    while (t.step()) {
      g.tasks.emplace_back(t.text(0, "a task's name"), t.text(1, "a task's status"));
      g.notes.push_back(t.text(2, "a task's note"));
    }
    t.reset();
    pu.bind(1, attempt);
    if (pu.step() && pu.integer(0, "the number of process rows") > 0) {
      GradebookProcess p;
      p.time_on_task = pu.real(1, "the time on task");
      p.idle_time = pu.real(2, "the idle time");
      p.commands = static_cast<int64_t>(pu.real(3, "the commands"));
      p.undos = static_cast<int64_t>(pu.real(4, "the undos"));
      p.redos = static_cast<int64_t>(pu.real(5, "the redos"));
      p.drags = static_cast<int64_t>(pu.real(6, "the drags"));
      p.pip_errors = static_cast<int64_t>(pu.real(7, "the PIP errors"));
      pc.bind(1, attempt);
      while (pc.step())
        p.checks.push_back({pc.integer(0, "a check's number"), pc.real(1, "a check's time"),
                            pc.integer(2, "a check's graded flag") != 0, pc.integer(3, "a check's done tasks"),
                            pc.integer(4, "a check's tasks")});
      pc.reset();
      g.process = p;
    }
    pu.reset();
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace c3d::grader
