#pragma once
// Typed errors of the kernel. A library function throws one of these; an
// executable turns it into a message and an exit code. A degenerate
// construction is not an error: it is an undefined object with a reason.
#include <stdexcept>
#include <string>

namespace c3d {

/// Base of every error the kernel throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command that is rejected: malformed, unknown op or field, wrong type,
/// unknown or wrong-kind reference, out-of-range number. The construction is
/// left exactly as it was before the command.
class CommandError : public Error {
 public:
  using Error::Error;
};

/// Thrown by a builder when an input violates a precondition that makes the
/// command invalid (e.g. a point that is not on the curve). At creation it
/// rejects the command; during a recomputation it makes the object undefined
/// with this message as the reason.
class InputRejected : public Error {
 public:
  using Error::Error;
};

/// Thrown by a builder when the current positions have no answer (a line
/// through two equal points). The object becomes undefined with this reason.
class Undefined : public Error {
 public:
  using Error::Error;
};

}  // namespace c3d
