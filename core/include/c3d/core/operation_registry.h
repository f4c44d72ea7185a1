#pragma once
// All operations of the construction language, listed once.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "c3d/core/operation.h"

namespace c3d {

class OperationRegistry {
 public:
  /// The registry with every built-in operation.
  static const OperationRegistry& builtin();

  void add(OperationSpec spec);
  const OperationSpec* find(std::string_view name) const;
  /// In registration order (stable: menus and docs list them so).
  const std::vector<std::unique_ptr<OperationSpec>>& all() const { return ops_; }

 private:
  std::vector<std::unique_ptr<OperationSpec>> ops_;
  std::map<std::string, const OperationSpec*, std::less<>> by_name_;
};

}  // namespace c3d
