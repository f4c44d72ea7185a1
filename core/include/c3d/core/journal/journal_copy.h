#pragma once
// Copying a journal from one store to another (`c3d journal import`): the
// header, every record in order and every checkpoint right after its
// command. The copy's export is identical to the original's.
//
// A source without any checkpoint (a JSON Lines file written by hand, by
// another program or exported with --no-checkpoints) gets them: the commands
// are followed in a shadow construction (CheckpointMaker) and a checkpoint is
// written after every `checkpoint_every`-th command, the same bytes the
// recorder writes. A source with checkpoints keeps exactly its own.
#include <cstddef>
#include <string>

#include "c3d/core/journal/checkpoint_maker.h"
#include "c3d/core/journal/journal_store.h"

namespace c3d::journal {

struct CopyOptions {
  std::size_t flush_every = 4096;  // records per transaction
  /// Checkpoints for a source that has none (0: none).
  std::size_t checkpoint_every = kDefaultCheckpointInterval;
  const OperationRegistry* registry = nullptr;  // nullptr: the builtin ops
};

struct CopyStats {
  std::size_t records = 0;
  std::size_t checkpoints = 0;       // copied or made
  std::size_t made_checkpoints = 0;  // of those, made by the copy
  /// Why the copy stopped making checkpoints early ("" if it did not).
  std::string checkpoint_error;
};

/// Writes `from` into `to` (which must be new: its header is written here)
/// and closes `to`. Throws JournalError.
CopyStats copy_journal(const JournalReader& from, JournalWriter& to, const CopyOptions& options);
/// The same, flushing every `flush_every` records, with the default checkpoints.
CopyStats copy_journal(const JournalReader& from, JournalWriter& to, std::size_t flush_every = 4096);

}  // namespace c3d::journal
