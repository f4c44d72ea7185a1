#include "c3d/core/journal/journal_copy.h"

#include <memory>
#include <vector>

namespace c3d::journal {

CopyStats copy_journal(const JournalReader& from, JournalWriter& to, const CopyOptions& options) {
  CopyStats stats;
  to.write_header(from.header());
  const std::vector<int64_t> cps = from.checkpoint_seqs();
  std::unique_ptr<CheckpointMaker> maker;
  if (cps.empty() && options.checkpoint_every > 0)
    maker = std::make_unique<CheckpointMaker>(
        options.checkpoint_every, options.registry ? *options.registry : OperationRegistry::builtin());
  std::size_t next = 0;
  from.for_each(0, [&](std::size_t, const Record& r) {
    to.append(r);
    ++stats.records;
    if (const auto* c = std::get_if<CommandRecord>(&r)) {
      if (maker) {
        if (auto cp = maker->after(*c)) {
          to.append_checkpoint(*cp);
          ++stats.checkpoints;
          ++stats.made_checkpoints;
        }
      }
      while (next < cps.size() && cps[next] < c->seq) ++next;
      if (next < cps.size() && cps[next] == c->seq) {
        if (auto cp = from.checkpoint_at_or_before(c->seq); cp && cp->seq == c->seq) {
          to.append_checkpoint(*cp);
          ++stats.checkpoints;
        }
        ++next;
      }
    }
    if (options.flush_every && stats.records % options.flush_every == 0) to.flush();
    return true;
  });
  if (maker) stats.checkpoint_error = maker->error();
  to.close();
  return stats;
}

CopyStats copy_journal(const JournalReader& from, JournalWriter& to, std::size_t flush_every) {
  CopyOptions options;
  options.flush_every = flush_every;
  return copy_journal(from, to, options);
}

}  // namespace c3d::journal
