#pragma once
// Checkpoints written while a session is recorded or imported
// (docs/journal.md "Checkpoints"): a shadow construction follows the
// journaled commands and, after every `every`-th command (seq a multiple of
// it), its whole state is captured (ConstructionSnapshot::capture). The
// shadow is built from the commands alone, like a replay, so the bytes depend
// only on the commands: a recording and an import of its export write the
// same checkpoints.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "c3d/core/journal/records.h"
#include "c3d/core/operation_registry.h"

namespace c3d {
class Construction;
}

namespace c3d::journal {

/// Commands between checkpoints by default: a seek then re-applies at most 63
/// commands, and capture (cost proportional to the history) runs once per 64.
inline constexpr std::size_t kDefaultCheckpointInterval = 64;

class CheckpointMaker {
 public:
  /// `every` 0: never a checkpoint (the commands are not even applied).
  explicit CheckpointMaker(std::size_t every = kDefaultCheckpointInterval,
                           const OperationRegistry& registry = OperationRegistry::builtin());
  ~CheckpointMaker();
  CheckpointMaker(const CheckpointMaker&) = delete;
  CheckpointMaker& operator=(const CheckpointMaker&) = delete;

  /// Applies the next journaled command (seq 1, 2, ... in order) to the
  /// shadow construction; returns the checkpoint after it when its seq is a
  /// multiple of `every`. Once the shadow cannot follow (a command it
  /// rejects, a seq out of order, a state hash other than the recorded one at
  /// a checkpoint), it stops: no more checkpoints, and error() says why.
  std::optional<Checkpoint> after(const CommandRecord& command);

  bool stopped() const { return !error_.empty(); }
  /// Why the maker stopped ("" while it follows the commands).
  const std::string& error() const { return error_; }
  std::size_t every() const { return every_; }
  /// Checkpoints made so far.
  std::size_t made() const { return made_; }

 private:
  std::size_t every_;
  std::unique_ptr<Construction> shadow_;
  int64_t last_seq_ = 0;
  std::size_t made_ = 0;
  std::string error_;
};

}  // namespace c3d::journal
