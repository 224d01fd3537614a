#include "fs/rcss/simple_messages.h"

#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;

Result<Side> get_side(const sexp::Value& v) {
  if (auto s = side_from_string(v.is_atom() ? v.text() : std::string_view())) return *s;
  return error_at(v, "expected side l or r, got '" + excerpt(v) + "'");
}

Result<PlayMode> get_play_mode(const sexp::Value& v) {
  if (v.is_atom())
    if (auto m = play_mode_from_string(v.text())) return *m;
  return error_at(v, "unknown play mode '" + excerpt(v) + "'");
}

Status expect_size(const sexp::Value& list, std::size_t n, std::string_view name) {
  if (list.size() != n)
    return error_at(list, std::string(name) + ": expected " + std::to_string(n - 1) + " argument(s), got " +
                              std::to_string(list.size() - 1));
  return ok_status();
}

void append_args(std::string& out, const std::vector<std::string>& args) {
  for (const auto& a : args) {
    out.push_back(' ');
    out.append(a);
  }
}

// Arguments kept as source text; strings keep their quotes so the text re-reads identically.
std::vector<std::string> collect_args(sexp::Value from) {
  std::vector<std::string> args;
  for (; from.valid(); from = from.next()) {
    std::string a;
    if (from.is_string()) append_quoted(a, from.text());
    else a.assign(from.text());
    args.push_back(std::move(a));
  }
  return args;
}

}  // namespace

Result<InitReply> InitReply::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "init"); !st) return st.error();
  InitReply r;
  if (list.size() == 2 && list[1].is("ok")) {
    r.kind = Kind::OfflineCoach;
    return r;
  }
  if (list.size() == 3 && list[2].is("ok")) {
    r.kind = Kind::OnlineCoach;
    FS_RCSS_TRY(r.side, get_side(list[1]));
    return r;
  }
  if (auto st = expect_size(list, 4, "init"); !st) return st.error();
  r.kind = Kind::Player;
  FS_RCSS_TRY(r.side, get_side(list[1]));
  FS_RCSS_TRY(r.unum, detail::get_int(list[2], "init unum"));
  FS_RCSS_TRY(r.play_mode, get_play_mode(list[3]));
  return r;
}
Result<InitReply> InitReply::parse(std::string_view text) { return detail::parse_single<InitReply>(text); }
std::string InitReply::to_string() const {
  switch (kind) {
    case Kind::OfflineCoach: return "(init ok)";
    case Kind::OnlineCoach: return std::string("(init ") + side_char(side) + " ok)";
    case Kind::Player: break;
  }
  std::string out = std::string("(init ") + side_char(side) + ' ';
  append_int(out, unum);
  out.push_back(' ');
  out.append(rcss::to_string(play_mode));
  out.push_back(')');
  return out;
}

Result<ReconnectReply> ReconnectReply::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "reconnect"); !st) return st.error();
  if (auto st = expect_size(list, 3, "reconnect"); !st) return st.error();
  ReconnectReply r;
  FS_RCSS_TRY(r.side, get_side(list[1]));
  FS_RCSS_TRY(r.play_mode, get_play_mode(list[2]));
  return r;
}
Result<ReconnectReply> ReconnectReply::parse(std::string_view text) {
  return detail::parse_single<ReconnectReply>(text);
}
std::string ReconnectReply::to_string() const {
  return std::string("(reconnect ") + side_char(side) + ' ' + std::string(rcss::to_string(play_mode)) + ')';
}

Result<ErrorMessage> ErrorMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "error"); !st) return st.error();
  if (auto st = expect_size(list, 2, "error"); !st) return st.error();
  if (!list[1].is_atom()) return error_at(list[1], "error: expected a reason atom");
  return ErrorMessage{std::string(list[1].text())};
}
Result<ErrorMessage> ErrorMessage::parse(std::string_view text) { return detail::parse_single<ErrorMessage>(text); }
std::string ErrorMessage::to_string() const { return "(error " + what + ")"; }

Result<WarningMessage> WarningMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "warning"); !st) return st.error();
  if (list.size() < 2 || !list[1].is_atom()) return error_at(list, "warning: expected a reason atom");
  return WarningMessage{std::string(list[1].text()), collect_args(list[1].next())};
}
Result<WarningMessage> WarningMessage::parse(std::string_view text) {
  return detail::parse_single<WarningMessage>(text);
}
std::string WarningMessage::to_string() const {
  std::string out = "(warning " + what;
  append_args(out, args);
  out.push_back(')');
  return out;
}

Result<OkMessage> OkMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "ok"); !st) return st.error();
  if (list.size() < 2 || !list[1].is_atom()) return error_at(list, "ok: expected a command atom");
  return OkMessage{std::string(list[1].text()), collect_args(list[1].next())};
}
Result<OkMessage> OkMessage::parse(std::string_view text) { return detail::parse_single<OkMessage>(text); }
std::string OkMessage::to_string() const {
  std::string out = "(ok " + what;
  append_args(out, args);
  out.push_back(')');
  return out;
}

Result<ThinkMessage> ThinkMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "think"); !st) return st.error();
  if (auto st = expect_size(list, 1, "think"); !st) return st.error();
  return ThinkMessage{};
}
Result<ThinkMessage> ThinkMessage::parse(std::string_view text) { return detail::parse_single<ThinkMessage>(text); }

Result<ScoreMessage> ScoreMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "score"); !st) return st.error();
  if (auto st = expect_size(list, 4, "score"); !st) return st.error();
  ScoreMessage s;
  FS_RCSS_TRY(s.time, detail::get_int(list[1], "score time"));
  FS_RCSS_TRY(s.our, detail::get_int(list[2], "score our"));
  FS_RCSS_TRY(s.their, detail::get_int(list[3], "score their"));
  return s;
}
Result<ScoreMessage> ScoreMessage::parse(std::string_view text) { return detail::parse_single<ScoreMessage>(text); }
std::string ScoreMessage::to_string() const {
  std::string out = "(score ";
  append_int(out, time);
  out.push_back(' ');
  append_int(out, our);
  out.push_back(' ');
  append_int(out, their);
  out.push_back(')');
  return out;
}

Result<ChangePlayerTypeMessage> ChangePlayerTypeMessage::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "change_player_type"); !st) return st.error();
  if (list.size() != 2 && list.size() != 3)
    return error_at(list, "change_player_type: expected UNUM [TYPE]");
  ChangePlayerTypeMessage m;
  FS_RCSS_TRY(m.unum, detail::get_int(list[1], "change_player_type unum"));
  if (list.size() == 3) {
    int type = 0;
    FS_RCSS_TRY(type, detail::get_int(list[2], "change_player_type type"));
    m.type = type;
  }
  return m;
}
Result<ChangePlayerTypeMessage> ChangePlayerTypeMessage::parse(std::string_view text) {
  return detail::parse_single<ChangePlayerTypeMessage>(text);
}
std::string ChangePlayerTypeMessage::to_string() const {
  std::string out = "(change_player_type ";
  append_int(out, unum);
  if (type) {
    out.push_back(' ');
    append_int(out, *type);
  }
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss
