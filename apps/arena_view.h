#pragma once
/// \file
/// The dashboard's view (web/arena_snapshot.h) of the mission's arena at one camera frame: the
/// robots with their agents' states, the landmarks and stations (covered when a robot is within
/// distance 5, SPEC §4). Shared by `coral demo --web` and `coral web --showcase`.

#include <string>

#include "robots/agents/mission.h"
#include "web/arena_snapshot.h"

namespace coral::apps {

/// The frame, titled "<what>: to the landmarks, t = N s" (or "back to the stations").
web::ArenaSnapshot arena_frame(const robots::agents::MissionSnapshot& snapshot,
                               const std::string& what);

}  // namespace coral::apps
