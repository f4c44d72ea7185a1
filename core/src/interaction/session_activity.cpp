#include "c3d/core/interaction/session_activity.h"

#include "c3d/core/interaction/sample_replay.h"

namespace c3d::interaction {

std::vector<journal::UserActivity> session_activity(const journal::JournalReader& reader,
                                                    const journal::ActivityOptions& options) {
  journal::ActivityCounter counter(options);
  std::size_t commands = 0, samples = 0;
  reader.for_each(0, [&](std::size_t, const journal::Record& r) {
    commands += std::holds_alternative<journal::CommandRecord>(r);
    samples += std::holds_alternative<journal::Sample>(r);
    counter.add(r);
    return true;
  });
  if (commands > 0 || samples == 0) return counter.users();
  journal::ActivityCounter derived(options);
  SampleReplayOptions replay;
  replay.interaction = recorded_interaction_options(reader.header());
  replay.interaction.record_hashes = false;
  SampleReplaySinks sinks;
  sinks.command = [&](const DerivedCommand& d) { derived.add_command(d.record); };
  sinks.event = [&](const journal::EventRecord& e) { derived.add_event(e); };
  Construction scratch;
  replay_samples(reader, scratch, replay, sinks);
  return derived.users();
}

}  // namespace c3d::interaction
