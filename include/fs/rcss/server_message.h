#pragma once
/// @file
/// Every server->client message as one variant, and the dispatch that reads a datagram into it.

#include <string>
#include <string_view>
#include <variant>

#include "fs/common/result.h"
#include "fs/rcss/fullstate.h"
#include "fs/rcss/hear.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/player_type.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/rcss/server_param.h"
#include "fs/rcss/sexp.h"
#include "fs/rcss/simple_messages.h"

namespace fs::rcss {

using ServerMessage =
    std::variant<InitReply, ReconnectReply, ErrorMessage, WarningMessage, OkMessage, ThinkMessage, ScoreMessage,
                 ChangePlayerTypeMessage, ServerParam, PlayerParam, PlayerType, SenseBody, See, SeeGlobal, Hear,
                 FullState>;

/// Reads one server datagram (trailing NUL allowed). Errors: reader errors (with byte offset), an unknown
/// message head (`unknown server message 'X'`), or the typed parser's error.
Result<ServerMessage> parse_server_message(std::string_view datagram);

/// The message in rcssserver's text form (no trailing NUL).
std::string to_string(const ServerMessage& message);

/// The wire head of the message ("see", "sense_body", ...).
std::string_view message_name(const ServerMessage& message);

/// Reusable parser for the receive loop: keeps its reader arena between datagrams so the per-message cost is
/// the typed value alone.
class ServerMessageParser {
 public:
  Result<ServerMessage> parse(std::string_view datagram);

 private:
  sexp::Document doc_;
};

}  // namespace fs::rcss
