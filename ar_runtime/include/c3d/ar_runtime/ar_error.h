#pragma once
// The AR runtime's error: a camera that does not open, a malformed rig or
// camera file, an unreadable image. Executables turn it into a message and a
// non-zero exit; the library never aborts.
#include <string>

#include "c3d/core/errors.h"

namespace c3d::ar {

class ArError : public Error {
 public:
  using Error::Error;
};

}  // namespace c3d::ar
