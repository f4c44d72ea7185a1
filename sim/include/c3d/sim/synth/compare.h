#pragma once
// Comparing a session's construction with a script's: object by object in
// creation order, the script's ids mapped to the session's (SynthResult::ids),
// every field of `c3d eval` compared exactly or within a tolerance (for
// sessions with noise or on the desktop grid). The reasons of undefined
// objects are not compared: they name inputs by id.
#include <map>
#include <optional>
#include <string>

#include "c3d/core/construction.h"

namespace c3d::sim::synth {

struct CompareTolerance {
  double absolute = 0;  // numbers a, b agree when |a - b| <= absolute + relative * max(|a|, |b|)
  double relative = 0;
};

/// nullopt when they agree; else the first difference, as a sentence
/// ("object 3 ('k', interpolate): radius 0.25 in the script, 0.2512 in the session").
std::optional<std::string> compare_constructions(const Construction& script,
                                                 const Construction& session,
                                                 const std::map<std::string, std::string>& ids,
                                                 const CompareTolerance& tolerance = {});

}  // namespace c3d::sim::synth
