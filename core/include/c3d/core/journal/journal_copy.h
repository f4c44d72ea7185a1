#pragma once
// Copying a journal from one store to another (`c3d journal import`): the
// header, every record in order and every checkpoint right after its
// command. The copy's export is identical to the original's.
#include <cstddef>

#include "c3d/core/journal/journal_store.h"

namespace c3d::journal {

struct CopyStats {
  std::size_t records = 0;
  std::size_t checkpoints = 0;
};

/// Writes `from` into `to` (which must be new: its header is written here),
/// flushing every `flush_every` records, and closes `to`. Throws JournalError.
CopyStats copy_journal(const JournalReader& from, JournalWriter& to, std::size_t flush_every = 4096);

}  // namespace c3d::journal
