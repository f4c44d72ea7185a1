#pragma once
// The construction graph: objects in creation order, evaluated in dependency
// order, with move/set recomputing only the dependents of what changed, delete
// cascading, and undo/redo over the command history.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/object.h"
#include "c3d/core/operation_registry.h"
#include "c3d/core/user_tool.h"

namespace c3d {

struct ReferenceTarget;

/// What a command did.
struct CommandOutcome {
  std::string id;                // the created, moved, set or deleted object ("" for undo/redo)
  std::vector<std::string> ids;  // every object the command created, changed or removed
};

/// Whether `op` is one of the editing commands of construction.md (move,
/// set, delete, undo, redo): they create no object.
bool is_editing_op(std::string_view op);

class Construction {
 public:
  explicit Construction(const OperationRegistry& registry = OperationRegistry::builtin());
  ~Construction();
  Construction(const Construction&) = delete;
  Construction& operator=(const Construction&) = delete;

  /// Executes one command of construction.md (a creating op, move, set,
  /// delete, undo or redo). Throws CommandError and leaves the construction
  /// unchanged if the command is rejected.
  CommandOutcome apply(const nlohmann::json& command);

  /// Evaluates a creating command without changing anything (the PIP's
  /// preview). Throws CommandError like apply().
  Evaluation preview(const nlohmann::json& command) const;

  /// Live objects in creation order.
  std::vector<ObjectView> objects() const;
  std::size_t size() const { return live_count_; }
  /// The live object with this id, or nullopt.
  std::optional<ObjectView> find(std::string_view id) const;

  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ < history_.size(); }
  /// Number of commands that undo could take back (the undo position).
  std::size_t undo_position() const { return cursor_; }

  const OperationRegistry& registry() const { return registry_; }
  /// The user tool of this name (defined by `define_tool`), or null.
  const UserTool* find_tool(std::string_view name) const;
  /// User tools in the order they were defined (the PIP's Tools menu).
  std::vector<const UserTool*> tools() const;
  /// Id of a slot (live or not) for messages and serialization.
  const std::string& id_of_slot(int slot) const;

 private:
  struct Slot {
    std::shared_ptr<const Definition> definition;  // null: not live
    std::shared_ptr<const Evaluation> evaluation;
  };
  struct SlotChange {
    int slot;
    Slot before, after;
  };
  struct HistoryEntry {
    std::vector<SlotChange> changes;
    int64_t auto_id_before, auto_id_after;
    std::string drag;  // moves of one drag (same "drag" token, same object) merge
    int root = -1;
  };
  friend class ConstructionSnapshot;  // checkpoints: construction_snapshot.cpp

  CommandOutcome create(const nlohmann::json& command, const OperationSpec& op);
  CommandOutcome move(const nlohmann::json& command);
  CommandOutcome set(const nlohmann::json& command);
  CommandOutcome erase(const nlohmann::json& command);
  CommandOutcome undo();
  CommandOutcome redo();
  /// define_tool: adds a tool (user_tool.h); not an undo step.
  CommandOutcome define_tool(const nlohmann::json& command);
  /// Applies a user tool: its expanded steps as one undo step (user_tool.h).
  CommandOutcome apply_tool(const nlohmann::json& command, const UserTool& tool);
  /// Parses and evaluates a creating command and adds its slot to `entry`
  /// without committing. Returns the new object's id.
  std::string create_into(const nlohmann::json& command, const OperationSpec& op,
                          HistoryEntry& entry, int64_t& auto_id);
  /// Takes back the slots `entry` created (newest first), for a rejected tool application.
  void discard_created(const HistoryEntry& entry);

  std::shared_ptr<const Evaluation> evaluate(const Definition& def,
                                             const Evaluation* previous) const;
  /// Replaces `root`'s definition and recomputes it and its dependents,
  /// recording the changes in `entry`.
  void redefine(int root, std::shared_ptr<const Definition> def, HistoryEntry& entry);
  /// root and every slot depending on it, ascending (= dependency order).
  std::vector<int> dependents_closure(int root) const;
  void set_slot(int slot, const Slot& value);  // maintains ids and the dependents lists
  void commit(HistoryEntry entry);
  /// Folds a move into the previous entry when both belong to the same drag.
  bool merge_into_drag(HistoryEntry& entry);
  int slot_of(const nlohmann::json& command, const char* field) const;
  /// A live object as a command's field may reference it (command_parser.h).
  std::optional<ReferenceTarget> reference_target(const std::string& id) const;

  const OperationRegistry& registry_;
  std::vector<Slot> slots_;
  std::vector<std::vector<int>> dependents_;  // per slot, ascending
  std::vector<std::string> slot_ids_;         // id of each slot, kept after death
  std::map<std::string, int, std::less<>> live_ids_;
  std::size_t live_count_ = 0;
  std::vector<HistoryEntry> history_;
  std::size_t cursor_ = 0;
  int64_t auto_id_ = 0;
  std::vector<std::shared_ptr<const UserTool>> tools_;  // in definition order
  mutable std::vector<uint32_t> visit_mark_;
  mutable uint32_t visit_epoch_ = 0;
};

}  // namespace c3d
