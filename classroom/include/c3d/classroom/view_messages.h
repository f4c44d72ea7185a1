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

/// One user of the "users" message. `name` and `connected` come from the room.
nlohmann::ordered_json user_view_json(const interaction::UserView& view, const std::string& name,
                                      bool connected);

/// The "pip" message of a user.
nlohmann::ordered_json pip_json(int64_t user, const std::vector<interaction::Widget>& widgets,
                                const interaction::UserView& view);

}  // namespace c3d::classroom
