#include "c3d/core/journal/checkpoint_maker.h"

#include <exception>

#include "c3d/core/construction.h"
#include "c3d/core/construction_snapshot.h"
#include "c3d/core/state_hash.h"

namespace c3d::journal {

CheckpointMaker::CheckpointMaker(std::size_t every, const OperationRegistry& registry)
    : every_(every), shadow_(every ? std::make_unique<Construction>(registry) : nullptr) {}

CheckpointMaker::~CheckpointMaker() = default;

std::optional<Checkpoint> CheckpointMaker::after(const CommandRecord& command) {
  if (every_ == 0 || stopped()) return std::nullopt;
  // A record written by hand may leave seq out: then it is its position.
  const int64_t seq = command.seq > 0 ? command.seq : last_seq_ + 1;
  if (seq != last_seq_ + 1) {
    error_ = "command " + std::to_string(seq) + " follows command " + std::to_string(last_seq_);
    return std::nullopt;
  }
  try {
    shadow_->apply(nlohmann::json(command.command));
  } catch (const std::exception& e) {
    error_ = "command " + std::to_string(seq) + " is rejected when replayed: " + e.what();
    return std::nullopt;
  }
  last_seq_ = seq;
  if (seq % static_cast<int64_t>(every_) != 0) return std::nullopt;
  Checkpoint cp;
  cp.seq = seq;
  cp.hash = state_hash(*shadow_);
  if (command.hash && *command.hash != cp.hash) {
    // A checkpoint of another state than the recorded one would only be
    // refused by a seek; the session diverges from its replay here.
    error_ = "after command " + std::to_string(seq) + " the replayed state hash is " + cp.hash +
             ", the recording has " + *command.hash;
    return std::nullopt;
  }
  try {
    cp.state = ConstructionSnapshot::capture(*shadow_);
  } catch (const std::exception& e) {
    error_ = "the state after command " + std::to_string(seq) + " cannot be captured: " + e.what();
    return std::nullopt;
  }
  ++made_;
  return cp;
}

}  // namespace c3d::journal
