// `c3d journal export|import|info|verify`: copying, describing and checking
// session journals (docs/journal.md). Argument parsing and exit codes only.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "c3d/core/interaction/session_activity.h"
#include "c3d/core/journal/journal_copy.h"
#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/journal_verify.h"
#include "c3d/core/journal/key_file.h"
#include "c3d/core/journal/session_jsonl.h"
#include "c3d/core/journal/session_summary.h"
#include "c3d/core/journal/sqlite_journal.h"
#include "commands.h"

namespace c3d::tools {

namespace {

using namespace c3d::journal;

struct JournalOptions {
  std::string input, output, key, key_file;
  bool no_checkpoints = false;
  bool metrics = false;
  std::size_t checkpoint_every = journal::kDefaultCheckpointInterval;
};

/// Exit codes: 0 fine, 1 an error or a journal that is not intact, 3 nothing
/// could be verified (a JSON Lines file, or a keyed journal without its key).
constexpr int kNotVerifiable = 3;

std::optional<std::string> read_key(const JournalOptions& o) {
  if (!o.key.empty()) return o.key;
  if (o.key_file.empty()) return std::nullopt;
  return read_key_file(o.key_file);
}

/// "PATH: message", or "PATH:LINE: message" for a line of a session file.
int report(const std::string& path, const JournalError& e) {
  if (const auto* le = dynamic_cast<const SessionLineError*>(&e)) {
    std::string what = e.what();
    const std::string prefix = "line " + std::to_string(le->line()) + ": ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    std::cerr << path << ":" << le->line() << ": " << what << "\n";
  } else {
    std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) what = what.substr(path.size() + 2);
    std::cerr << path << ": " << what << "\n";
  }
  return 1;
}

int run_export(const JournalOptions& o) {
  try {
    auto reader = open_journal_reader(o.input);
    JsonlWriteOptions w;
    w.checkpoints = !o.no_checkpoints;
    std::ios::sync_with_stdio(false);
    write_session_jsonl(*reader, std::cout, w);
  } catch (const JournalError& e) {
    return report(o.input, e);
  }
  return 0;
}

int run_import(const JournalOptions& o) {
  std::unique_ptr<JournalReader> reader;
  try {
    reader = open_journal_reader(o.input);
  } catch (const JournalError& e) {
    return report(o.input, e);
  }
  bool created = false;
  try {
    SqliteJournalOptions opt;
    opt.key = read_key(o);
    SqliteJournalWriter writer(o.output, opt);
    created = true;
    CopyOptions copy;
    copy.checkpoint_every = o.checkpoint_every;
    const CopyStats stats = copy_journal(*reader, writer, copy);
    std::cerr << o.output << ": " << stats.records << " records, " << stats.checkpoints
              << " checkpoints";
    if (stats.made_checkpoints) std::cerr << " (" << stats.made_checkpoints << " made)";
    std::cerr << "\n";
    if (!stats.checkpoint_error.empty())
      std::cerr << o.output << ": note: no checkpoints after that: " << stats.checkpoint_error
                << "\n";
  } catch (const JournalError& e) {
    if (created) {
      // Our own half-written file: leave nothing that looks like a journal.
      std::error_code ec;
      for (const char* suffix : {"", "-wal", "-shm", "-journal"})
        std::filesystem::remove(o.output + suffix, ec);
    }
    return report(created ? o.output : o.input, e);
  }
  return 0;
}

std::string seconds(double t) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << t << " s";
  return s.str();
}

/// "user 0: 41.2 s on task (idle 12.0 s in 1 period), 14 commands (8 creating, ...)".
void print_metrics(const journal::JournalReader& reader) {
  std::cout << std::defaultfloat << std::setprecision(6) << "process metrics (idle: gaps over "
            << journal::ActivityOptions().idle_after << " s):\n";
  const auto users = interaction::session_activity(reader);
  if (users.empty()) std::cout << "  no commands or UI events\n";
  for (const auto& a : users) {
    std::cout << "  user " << a.user << ": " << seconds(a.time_on_task) << " on task (t " << seconds(a.first_t)
              << " to " << seconds(a.last_t) << "), idle " << seconds(a.idle_time) << " in " << a.idle_periods
              << (a.idle_periods == 1 ? " period" : " periods") << "\n";
    std::cout << "    commands " << a.commands << ": creating " << a.creating << ", set/delete " << a.edits << ", undo "
              << a.undos << ", redo " << a.redos << ", moves " << a.moves << " in " << a.drags
              << (a.drags == 1 ? " drag" : " drags") << " (path " << std::fixed << std::setprecision(3)
              << a.drag_path << std::defaultfloat << " m)\n";
    std::cout << "    PIP errors " << a.pip_errors << "; menus opened " << a.menu_opens;
    for (std::size_t i = 0; i < a.menus.size(); ++i) std::cout << (i ? ", " : " (") << a.menus[i];
    std::cout << (a.menus.empty() ? "" : ")") << "\n";
  }
}

int run_info(const JournalOptions& o) {
  try {
    auto reader = open_journal_reader(o.input);
    const auto* sqlite = dynamic_cast<const SqliteJournalReader*>(reader.get());
    const SessionSummary s = summarize_session(*reader);
    std::cout << "file: " << o.input << " ("
              << (sqlite ? "SQLite journal" : "JSON Lines session") << ", version "
              << s.header.version << ")\n";
    for (const char* key : {"student", "exercise"})
      if (s.header.fields.contains(key))
        std::cout << key << ": " << s.header.fields[key].dump() << "\n";
    std::cout << "records: " << s.records << " (samples " << s.samples << ", commands "
              << s.commands << ", other " << s.events << "; checkpoints " << s.checkpoints << ")\n";
    std::cout << "duration: " << seconds(s.duration()) << " (t " << seconds(s.first_t) << " to "
              << seconds(s.last_t) << ")\n";
    std::cout << "users: " << s.users.size();
    for (std::size_t i = 0; i < s.users.size(); ++i) std::cout << (i ? ", " : " (") << s.users[i];
    std::cout << (s.users.empty() ? "" : ")") << "\n";
    std::cout << "devices: " << s.devices.size() << "\n";
    for (const auto& d : s.devices)
      std::cout << "  " << std::left << std::setw(10) << d.name << std::right << std::setw(9)
                << d.samples << " samples " << std::fixed << std::setprecision(1) << std::setw(8)
                << d.rate_hz() << " Hz  (t " << seconds(d.first_t) << " to " << seconds(d.last_t)
                << ")\n";
    std::cout << std::defaultfloat;
    std::cout << "commands: " << s.commands << " (undo " << s.undos << ", redo " << s.redos << ")\n";
    if (!s.events_by_key.empty()) {
      std::cout << "other records:";
      for (const auto& [k, n] : s.events_by_key) std::cout << " " << k << " " << n << ";";
      std::cout << "\n";
    }
    std::cout << "samples lost while recording: " << s.dropped_samples << " dropped, "
              << s.invalid_samples << " invalid\n";
    if (s.out_of_order) std::cout << "records out of time order: " << s.out_of_order << "\n";
    if (sqlite) {
      const std::size_t bytes = sqlite->file_bytes();
      std::cout << "storage: " << bytes << " bytes";
      if (s.samples)
        std::cout << ", " << std::fixed << std::setprecision(1)
                  << static_cast<double>(bytes) / static_cast<double>(s.samples) << " per sample"
                  << std::defaultfloat;
      std::cout << "\n";
      std::cout << "integrity: SQLite " << sqlite->integrity_check() << "; chain "
                << sqlite->digest_algorithm() << ": ";
      VerifyOptions v;
      v.key = read_key(o);
      const VerifyReport r = verify_journal(*sqlite, v);
      std::cout << r.message << "\n";
    } else {
      const auto* jsonl = dynamic_cast<const JsonlSessionReader*>(reader.get());
      if (jsonl && jsonl->stats().skipped_keys)
        std::cout << "keys skipped (unknown to c3d): " << jsonl->stats().skipped_keys << "\n";
      std::cout << "integrity: a JSON Lines session has no digest chain\n";
    }
    if (o.metrics) print_metrics(*reader);
  } catch (const JournalError& e) {
    return report(o.input, e);
  } catch (const Error& e) {  // a header whose interaction options are malformed
    std::cerr << o.input << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int run_verify(const JournalOptions& o) {
  try {
    auto reader = open_journal_reader(o.input);
    const auto* sqlite = dynamic_cast<const SqliteJournalReader*>(reader.get());
    if (!sqlite) {
      std::cerr << o.input << ": a JSON Lines session has no digest chain, so there is nothing "
                << "to verify (verify the SQLite journal it was exported from)\n";
      return kNotVerifiable;
    }
    VerifyOptions v;
    v.key = read_key(o);
    const VerifyReport r = verify_journal(*sqlite, v);
    if (r.key_missing) {
      std::cerr << o.input << ": " << r.message << "\n";
      return kNotVerifiable;
    }
    if (!r.intact) {
      std::cerr << o.input << ": " << r.message << "\n";
      return 1;
    }
    std::cout << o.input << ": " << r.message << "\n";
  } catch (const JournalError& e) {
    return report(o.input, e);
  }
  return 0;
}

void add_key_options(CLI::App* sub, JournalOptions& o) {
  auto* k = sub->add_option("--key", o.key, "the teacher's key (HMAC-SHA256 chain)");
  sub->add_option("--key-file", o.key_file, "a file holding the teacher's key")->excludes(k);
}

}  // namespace

Runner add_journal_command(CLI::App& app) {
  auto opt = std::make_shared<JournalOptions>();
  CLI::App* sub =
      app.add_subcommand("journal", "Export, import, describe or verify session journals");
  sub->require_subcommand(1);

  CLI::App* exp = sub->add_subcommand("export", "Write a journal as JSON Lines to stdout");
  exp->add_option("journal", opt->input, "journal (.sqlite) or session file (.jsonl)")->required();
  exp->add_flag("--no-checkpoints", opt->no_checkpoints, "leave the checkpoints out");

  CLI::App* imp = sub->add_subcommand("import", "Make a SQLite journal from a JSON Lines session");
  imp->add_option("session", opt->input, "session file (.jsonl)")->required();
  imp->add_option("journal", opt->output, "new journal (.sqlite); must not exist")->required();
  add_key_options(imp, *opt);
  imp->add_option("--checkpoint-every", opt->checkpoint_every,
                  "for a session without checkpoints: one after every Nth command (0: none)")
      ->check(CLI::NonNegativeNumber);

  CLI::App* info = sub->add_subcommand("info", "Describe a session");
  info->add_option("journal", opt->input, "journal (.sqlite) or session file (.jsonl)")->required();
  add_key_options(info, *opt);
  info->add_flag("--metrics", opt->metrics,
                 "also how the session went, per user: time on task, commands, undos, drags, PIP errors, "
                 "menus, idle time (a session of samples only through the interaction layer)");

  CLI::App* ver = sub->add_subcommand(
      "verify", "Check a journal's digest chain; exit 1 naming the first bad record");
  ver->add_option("journal", opt->input, "journal (.sqlite)")->required();
  add_key_options(ver, *opt);

  return [opt, exp, imp, info, ver] {
    try {
      if (exp->parsed()) return run_export(*opt);
      if (imp->parsed()) return run_import(*opt);
      if (info->parsed()) return run_info(*opt);
      if (ver->parsed()) return run_verify(*opt);
    } catch (const JournalError& e) {
      return report(opt->key_file.empty() ? opt->input : opt->key_file, e);
    }
    return 2;
  };
}

}  // namespace c3d::tools
