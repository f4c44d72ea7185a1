#include "c3d/core/journal/journal_copy.h"

#include <vector>

namespace c3d::journal {

CopyStats copy_journal(const JournalReader& from, JournalWriter& to, std::size_t flush_every) {
  CopyStats stats;
  to.write_header(from.header());
  const std::vector<int64_t> cps = from.checkpoint_seqs();
  std::size_t next = 0;
  from.for_each(0, [&](std::size_t, const Record& r) {
    to.append(r);
    ++stats.records;
    if (const auto* c = std::get_if<CommandRecord>(&r)) {
      while (next < cps.size() && cps[next] < c->seq) ++next;
      if (next < cps.size() && cps[next] == c->seq) {
        if (auto cp = from.checkpoint_at_or_before(c->seq); cp && cp->seq == c->seq) {
          to.append_checkpoint(*cp);
          ++stats.checkpoints;
        }
        ++next;
      }
    }
    if (flush_every && stats.records % flush_every == 0) to.flush();
    return true;
  });
  to.close();
  return stats;
}

}  // namespace c3d::journal
