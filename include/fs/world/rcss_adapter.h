#pragma once
/// @file
/// Converts fs_rcss's typed server messages into the world model's percepts: landmark ids become their global
/// positions (rcss::kLandmarks), upper-case "close" objects keep only what they carry, everything else is copied.

#include "fs/rcss/fullstate.h"
#include "fs/rcss/player_type.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/world/percepts.h"

namespace fs::world {

SeePercept to_percept(const rcss::See& see);
BodyPercept to_percept(const rcss::SenseBody& body);
/// Fullstate is global (not mirrored); the world model converts it to its own frame.
FullstatePercept to_percept(const rcss::FullState& fs);
PlayerTypeParams to_params(const rcss::PlayerType& t);
SideId to_side(rcss::Side s);

}  // namespace fs::world
