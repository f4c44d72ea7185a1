#include "c3d/classroom/replay_view.h"

#include "c3d/core/journal/journal_open.h"
#include "c3d/core/journal/replay.h"

namespace c3d::classroom {

ReplayView::ReplayView(const std::string& path) : reader_(journal::open_journal_reader(path)) {
  const std::size_t n = reader_->record_count();
  if (n > 0)
    reader_->for_each(n - 1, [&](std::size_t, const journal::Record& r) {
      duration_ = journal::time_of(r);
      return false;
    });
}

ReplayView::~ReplayView() = default;

SceneDiff ReplayView::seek(double t) {
  construction_ = std::make_unique<Construction>();
  journal::ReplayOptions o;
  o.until_t = t;
  o.seek = true;
  journal::Replayer replayer(*reader_, *construction_, o);
  replayer.advance();
  position_ = t;
  return stream_.update(*construction_);
}

}  // namespace c3d::classroom
