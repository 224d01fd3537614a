#include "fs/rcss/server_message.h"

#include "param_codec.h"
#include "parse_util.h"

namespace fs::rcss {
namespace {

template <class T>
Result<ServerMessage> wrap(Result<T> r) {
  if (!r) return r.error();
  return ServerMessage(std::move(*r));
}

Result<ServerMessage> dispatch(const sexp::Document& doc, std::string_view datagram) {
  if (doc.roots().size() != 1)
    return Error{"expected one message per datagram, got " + std::to_string(doc.roots().size()), -1};
  const sexp::Value list = doc.front();
  const sexp::Value head = list.first();
  if (!head.is_atom()) return detail::error_at(list, "message without a name");
  const std::string_view h = head.text();
  // Most frequent first.
  if (h == "see") return wrap(See::from_sexp(list));
  if (h == "sense_body") return wrap(SenseBody::from_sexp(list));
  if (h == "hear") return wrap(Hear::from_sexp(list));
  if (h == "fullstate") return wrap(FullState::from_sexp(list));
  if (h == "think") return wrap(ThinkMessage::from_sexp(list));
  if (h == "see_global") return wrap(SeeGlobal::from_sexp(list));
  if (h == "init") return wrap(InitReply::from_sexp(list));
  if (h == "reconnect") return wrap(ReconnectReply::from_sexp(list));
  if (h == "error") return wrap(ErrorMessage::from_sexp(list));
  if (h == "warning") return wrap(WarningMessage::from_sexp(list));
  if (h == "ok") return wrap(OkMessage::from_sexp(list));
  if (h == "score") return wrap(ScoreMessage::from_sexp(list));
  if (h == "change_player_type") return wrap(ChangePlayerTypeMessage::from_sexp(list));
  // The parameter messages are rare and re-read from text by their own parsers.
  if (h == "server_param") return wrap(ServerParam::parse(datagram));
  if (h == "player_param") return wrap(PlayerParam::parse(datagram));
  if (h == "player_type") return wrap(PlayerType::parse(datagram));
  return detail::error_at(head, "unknown server message '" + detail::excerpt(head) + "'");
}

}  // namespace

Result<ServerMessage> ServerMessageParser::parse(std::string_view datagram) {
  if (auto st = doc_.parse(datagram); !st) return st.error();
  return dispatch(doc_, datagram);
}

Result<ServerMessage> parse_server_message(std::string_view datagram) {
  ServerMessageParser parser;
  return parser.parse(datagram);
}

std::string to_string(const ServerMessage& message) {
  return std::visit([](const auto& m) { return m.to_string(); }, message);
}

std::string_view message_name(const ServerMessage& message) {
  static constexpr std::string_view kNames[] = {
      "init", "reconnect", "error", "warning", "ok", "think", "score", "change_player_type", "server_param",
      "player_param", "player_type", "sense_body", "see", "see_global", "hear", "fullstate"};
  static_assert(std::size(kNames) == std::variant_size_v<ServerMessage>);
  return kNames[message.index()];
}

}  // namespace fs::rcss
