#pragma once
/// @file
/// The first datagram of a client, parsed exactly as rcssserver 19 does (src/stadium.cpp parsePlayerInit,
/// parseMonitorInit, parseCoachInit, parseOnlineCoachInit). Those use sscanf, so the accepted forms and the error
/// chosen for a bad form follow sscanf's rules; they are re-implemented here by hand (no sscanf on client bytes).

#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace fs::server {

/// `(init TEAM [(version V)] [(goalie)])` on the player port.
struct PlayerInitRequest {
  std::string team;      ///< 1..15 characters of the team-name set (see is_team_name_char)
  double version = 3.0;  ///< protocol version; rcssserver's default when `(version V)` is absent
  bool goalie = false;
};
/// `(reconnect TEAM UNUM)` on the player port.
struct ReconnectRequest {
  std::string team;
  int unum = 0;
};
/// `(dispinit)` or `(dispinit version N)` on the player port (a monitor).
struct MonitorInitRequest {
  double version = 1.0;
};
/// `(init TEAM [COACHNAME] [(version V)])` on the online-coach port.
struct OnlineCoachInitRequest {
  std::string team;
  std::string coach_name;
  double version = 5.0;  ///< rcssserver's default for online coaches
};
/// The exact reply rcssserver sends for a refused first datagram, e.g. `(error unknown_command)`.
struct HandshakeError {
  std::string reply;
};

using PlayerPortRequest = std::variant<PlayerInitRequest, ReconnectRequest, MonitorInitRequest, HandshakeError>;
using OnlineCoachRequest = std::variant<OnlineCoachInitRequest, HandshakeError>;

/// True for the characters rcssserver's `%15[+-_a-zA-Z0-9]` accepts. With glibc, `+-_` is the range '+'..'_'
/// (0x2B..0x5F: digits, upper case and `+,-./:;<=>?@[\]^_`); plus a-z.
bool is_team_name_char(char c);

/// The text rcssserver works on: the datagram up to its first NUL, one trailing '\n' removed.
std::string_view datagram_text(std::string_view datagram);

/// A datagram from an address that is not yet a client, on the player port. `reconnect_allowed` is false during
/// play_on (the reply is then `(error cannot_reconnect_while_playon)`).
PlayerPortRequest parse_player_port_handshake(std::string_view datagram, bool reconnect_allowed);

/// A datagram from an address that is not yet a client, on the online-coach port.
OnlineCoachRequest parse_online_coach_handshake(std::string_view datagram);

/// Versions fs_server serves to players: rcssserver registers 1..19 (the integer part counts).
bool is_supported_player_version(double version);

}  // namespace fs::server
