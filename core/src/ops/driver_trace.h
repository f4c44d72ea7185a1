#pragma once
// Internal: what a locus samples. The objects between a driver (a point glued
// to a curve, or an object with an angle) and a traced object are
// re-evaluated with the driver's running field replaced, in scratch: the
// construction, its history and its evaluations are never touched.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c3d/core/build_inputs.h"
#include "c3d/core/object.h"

namespace c3d::ops {

/// How a driver runs: the field that takes the running value and, where the
/// driver has one, its natural range.
struct DriverRun {
  std::string field;                  // "t" (glued point) or "angle" (degrees)
  std::optional<std::pair<double, double>> natural_range;  // the curve's parameter range
  bool periodic = false;              // the natural range is a period
};

/// Whether `op` traces part of the construction: a tracing operation's
/// first field is the traced object, and it has the fields "driver" and
/// "support" (a RefList the kernel fills with every object the trace reads,
/// so that they are inputs: dependents follow, checkpoints rebuild). The
/// construction builds it even when those objects are undefined at the
/// current positions.
bool is_tracing(const OperationSpec& op);

/// Fills the field "support" of a tracing operation's definition (the
/// driver, the traced object, every object between them and every input of
/// those) and its inputs; does nothing for other operations. Throws
/// CommandError if the traced object does not depend on the driver, if the
/// driver cannot run, or if the command gave another support.
void fill_support(Definition& def, const DefinitionOf& definition_of);

class DriverTrace {
 public:
  /// `in` are the tracing operation's inputs (fields "driver", `traced_field`
  /// and "support").
  DriverTrace(const BuildInputs& in, const char* traced_field);

  const DriverRun& run() const { return run_; }
  /// The driver's running value now (where the construction stands).
  double current() const { return current_; }
  /// The traced object's value with the driver's running field at s; nullopt
  /// (and the reason, if asked) where it is undefined.
  std::optional<Value> at(double s, std::string* reason = nullptr);

 private:
  const BuildInputs& in_;
  DriverRun run_;
  std::vector<int> path_;  // driver first, traced last, ascending slots
  std::vector<const Definition*> definitions_;
  Definition driver_;      // the driver's definition; its running field changes
  std::vector<std::optional<Value>> scratch_;
  std::vector<std::optional<Value>> previous_;  // the construction's values now
  double current_ = 0;
  /// Every sample's values by driver value: an intersection on the path
  /// follows its branch from the nearest sample (continuity along the trace,
  /// whatever order the sampling takes).
  std::map<double, std::vector<std::optional<Value>>> samples_;
};

/// How `driver` runs (InputRejected with a sentence if it cannot).
DriverRun driver_run(const Definition& driver, const Value* driver_object, const std::string& id);

}  // namespace c3d::ops
