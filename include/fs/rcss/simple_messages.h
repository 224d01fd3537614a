#pragma once
/// @file
/// The short server->client messages: init/reconnect replies, error, warning, ok, think, score,
/// change_player_type (rcssserver src/initsender*.cpp, src/player.cpp, src/coach.cpp).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/play_mode.h"
#include "fs/rcss/types.h"

namespace fs::rcss {

namespace sexp { class Value; }

/// `(init SIDE UNUM PLAYMODE)` (player), `(init SIDE ok)` (online coach), `(init ok)` (offline coach).
struct InitReply {
  enum class Kind { Player, OnlineCoach, OfflineCoach };
  Kind kind = Kind::Player;
  Side side = Side::Left;       ///< Player, OnlineCoach
  int unum = 0;                 ///< Player
  PlayMode play_mode = PlayMode::BeforeKickOff;  ///< Player

  static Result<InitReply> parse(std::string_view text);
  static Result<InitReply> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const InitReply&) const = default;
};

/// `(reconnect SIDE PLAYMODE)`
struct ReconnectReply {
  Side side = Side::Left;
  PlayMode play_mode = PlayMode::BeforeKickOff;

  static Result<ReconnectReply> parse(std::string_view text);
  static Result<ReconnectReply> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const ReconnectReply&) const = default;
};

/// `(error WHAT)`, e.g. illegal_command_form, no_more_team, unknown_command.
struct ErrorMessage {
  std::string what;

  static Result<ErrorMessage> parse(std::string_view text);
  static Result<ErrorMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const ErrorMessage&) const = default;
};

/// `(warning WHAT ...)`, e.g. moving_to_opponent_field, message_not_null_terminated; extra tokens kept verbatim.
struct WarningMessage {
  std::string what;
  std::vector<std::string> args;  ///< further tokens as written (lists as their full text)

  static Result<WarningMessage> parse(std::string_view text);
  static Result<WarningMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const WarningMessage&) const = default;
};

/// `(ok WHAT ARG...)`: `(ok synch_see)`, `(ok eye on)`, `(ok clang (ver 8 8))`, `(ok compression 1)`,
/// `(ok change_player_type 3 5)`, `(ok look T ...)`, ... The arguments are kept as their source text.
struct OkMessage {
  std::string what;
  std::vector<std::string> args;

  static Result<OkMessage> parse(std::string_view text);
  static Result<OkMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const OkMessage&) const = default;
};

/// `(think)`: synch mode, the server waits for `(done)`.
struct ThinkMessage {
  static Result<ThinkMessage> parse(std::string_view text);
  static Result<ThinkMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const { return "(think)"; }
  bool operator==(const ThinkMessage&) const = default;
};

/// `(score T OUR THEIR)` reply to the `(score)` command.
struct ScoreMessage {
  int time = 0;
  int our = 0;
  int their = 0;

  static Result<ScoreMessage> parse(std::string_view text);
  static Result<ScoreMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const ScoreMessage&) const = default;
};

/// `(change_player_type UNUM TYPE)` for a teammate, `(change_player_type UNUM)` for an opponent.
struct ChangePlayerTypeMessage {
  int unum = 0;
  std::optional<int> type;  ///< absent for opponents

  static Result<ChangePlayerTypeMessage> parse(std::string_view text);
  static Result<ChangePlayerTypeMessage> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const ChangePlayerTypeMessage&) const = default;
};

}  // namespace fs::rcss
