#pragma once
// The classroom's error: a sentence for the teacher or the client.
#include "c3d/core/errors.h"

namespace c3d::classroom {

class ClassError : public Error {
 public:
  using Error::Error;
};

}  // namespace c3d::classroom
