#include "build_evaluation.h"

#include <Standard_Failure.hxx>

namespace c3d {

void build_evaluation(const Definition& def, const BuildInputs& inputs, Evaluation& out) {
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
