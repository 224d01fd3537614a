#pragma once
/// @file
/// What our players tell each other by `say` (rcssserver: at most say_msg_size 10 characters of
/// `[-0-9a-zA-Z ().+*/?<>_]`, heard next cycle within audio_cut_dist 50 m, one message per team per listener per
/// cycle): the ball as the sender sees it and the sender's own position, so teammates who cannot see the ball
/// still know where it is. One message = 'b' + 6 characters for the ball (x, y by 0.1 m, velocity by 0.05
/// m/cycle) + 3 for the sender (by 0.5 m), numbers in base 71 (the alphabet without space and parentheses).
/// The speaker is the player who sees the ball this cycle and is, by its own view, the teammate nearest to it,
/// so usually one player speaks.

#include <optional>
#include <string>
#include <string_view>

#include "fs/common/vector2d.h"
#include "fs/world/world_model.h"

namespace fs::agent {

struct BallMessage {
  Vector2D ball_pos, ball_vel;  ///< own frame (teammates share it), m and m/cycle
  Vector2D sender_pos;          ///< own frame, m
};

/// Exactly 10 characters; values outside the pitch (+-5 m) and speeds beyond 3 m/cycle are clamped.
std::string encode(const BallMessage& m);
/// nullopt for anything that is not a message of ours (wrong length, letter or digit).
std::optional<BallMessage> decode(std::string_view text);

/// This cycle's message, or nullopt when this player is not the one to speak.
std::optional<std::string> compose(const world::WorldModel& wm);
/// Merges a message heard from teammate `sender` (said last cycle) into the world model.
void apply(world::WorldModel& wm, int sender, const BallMessage& m);

}  // namespace fs::agent
