#pragma once
// What a client needs to draw the users and their panels, as JSON: a user's
// view from the interaction layer (poses, selection, highlight, status line,
// help note, menus, layers) and the widgets of the user's PIP in panel
// coordinates (docs/classroom.md "users", "pip").
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/interaction/interaction_layer.h"

namespace c3d::classroom {

/// What the room knows of a user besides the interaction layer's view.
struct UserExtras {
  std::string name;
  bool connected = false;
  int64_t buttons = 0;                      // the pen's, from its latest sample
  nlohmann::ordered_json placement = nullptr;  // {pos, rot} once the user placed the world
};

/// One user of the "users" message.
nlohmann::ordered_json user_view_json(const interaction::UserView& view, const UserExtras& extras);

/// The "pip" message of a user.
nlohmann::ordered_json pip_json(int64_t user, const std::vector<interaction::Widget>& widgets,
                                const interaction::UserView& view);

}  // namespace c3d::classroom
