#include "build_evaluation.h"

#include <algorithm>

#include <Standard_Failure.hxx>

namespace c3d {

namespace {

/// The first referenced value whose kind its field does not take, as a
/// reason: an input that was undefined when referenced (OperationSpec::results)
/// and turned out another kind.
std::optional<std::string> input_of_wrong_kind(const Definition& def, const BuildInputs& inputs) {
  std::optional<std::string> reason;
  for (std::size_t i = 0; i < def.fields.size() && !reason; ++i) {
    const FieldSpec& f = def.op->fields[i];
    if (f.kinds.empty()) continue;
    auto check = [&](const Ref& r) {
      const Value* v = inputs.value_of(r.slot);
      if (!reason && v && !f.kinds.contains(kind_of(*v)))
        reason = "its input '" + inputs.id_of(r.slot) + "' is a " + std::string(kind_name(kind_of(*v))) +
                 ", and '" + f.name + "' takes a " + f.kinds.describe();
    };
    if (auto* r = std::get_if<Ref>(&def.fields[i])) check(*r);
    else if (auto* l = std::get_if<std::vector<Ref>>(&def.fields[i])) std::for_each(l->begin(), l->end(), check);
    else if (auto* g = std::get_if<std::vector<std::vector<Ref>>>(&def.fields[i]))
      for (const auto& row : *g) std::for_each(row.begin(), row.end(), check);
  }
  return reason;
}

}  // namespace

void build_evaluation(const Definition& def, const BuildInputs& inputs, Evaluation& out) {
  if (auto reason = input_of_wrong_kind(def, inputs)) {
    out.reason = std::move(*reason);
    return;
  }
  try {
    Value v = def.op->build(inputs);
    if (!is_finite(v)) {
      out.reason = "the result is not finite (the construction degenerates here)";
      return;
    }
    out.kind = kind_of(v);
    out.value = std::move(v);
  } catch (const Undefined& e) {
    out.reason = e.what();
  } catch (const InputRejected&) {
    throw;
  } catch (const Standard_Failure& e) {
    out.reason = std::string("OpenCASCADE could not compute it (") + e.DynamicType()->Name() +
                 (e.GetMessageString()[0] ? ": " : "") + e.GetMessageString() + ")";
  } catch (const std::exception& e) {
    out.reason = std::string("it could not be computed: ") + e.what();
  }
}

}  // namespace c3d
