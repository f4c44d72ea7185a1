#pragma once
// OpenCASCADE reports failures with exceptions of its own (Standard_Failure,
// not derived from std::exception). Core's geometry functions that call it
// translate them here, at that one boundary, into Undefined, so everything
// above core (renderer, picking, classroom, grader) handles core's errors
// only and includes no OpenCASCADE header for it.
#include <Standard_Failure.hxx>

#include <string>

#include "c3d/core/errors.h"

namespace c3d::detail {

template <class F>
auto occt_guarded(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Standard_Failure& e) {
    throw Undefined(std::string(what) + ": OpenCASCADE failed: " + e.GetMessageString());
  }
}

}  // namespace c3d::detail
