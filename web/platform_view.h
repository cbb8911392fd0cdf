#pragma once
/// \file
/// The platform view of the dashboard, as JADE's management GUI shows it: containers with their
/// agents and states (from the AMS's white pages), and the DF's registrations with services.

#include <nlohmann/json.hpp>

#include "platform/platform.h"

namespace coral::web {

/// `{"name", "messages_routed", "containers": [{"name", "agents": [{"name", "state"}]}],
///   "df": [{"agent", "services": [{"name", "type"}]}]}`; thread-safe.
nlohmann::json platform_view(platform::Platform& platform);

}  // namespace coral::web
