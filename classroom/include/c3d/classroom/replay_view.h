#pragma once
// A recorded journal as the teacher's timeline shows it: the construction at
// any moment, reached through the journal's checkpoints (a seek re-applies
// at most the commands since the last checkpoint), as scene diffs against
// what the teacher's view already has.
#include <memory>
#include <string>

#include "c3d/classroom/scene_stream.h"
#include "c3d/core/construction.h"
#include "c3d/core/journal/journal_store.h"

namespace c3d::classroom {

class ReplayView {
 public:
  /// Opens a journal (SQLite or JSON Lines). Throws JournalError.
  explicit ReplayView(const std::string& path);
  ~ReplayView();
  /// Time of the journal's last record.
  double duration() const { return duration_; }
  /// The construction after every record with t <= `t`, as what changed
  /// since the last seek (everything at the first).
  SceneDiff seek(double t);
  double position() const { return position_; }

 private:
  std::unique_ptr<journal::JournalReader> reader_;
  std::unique_ptr<Construction> construction_;
  SceneStream stream_;
  double duration_ = 0, position_ = 0;
};

}  // namespace c3d::classroom
