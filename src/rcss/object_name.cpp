#include "fs/rcss/object_name.h"

#include "parse_util.h"

namespace fs::rcss {

using detail::error_at;
using detail::excerpt;

Result<ObjectName> ObjectName::from_sexp(const sexp::Value& name) {
  ObjectName n;
  if (auto st = read(name, n); !st) return st.error();
  return n;
}

Status ObjectName::read(const sexp::Value& name, ObjectName& n) {
  if (!name.is_list() || name.size() == 0 || !name.first().is_atom())
    return error_at(name, "expected an object name list, got '" + excerpt(name) + "'");
  const std::string_view head = name.first().text();
  const std::size_t size = name.size();
  if (head.size() == 1 && head[0] >= 'A' && head[0] <= 'Z') {
    if (size != 1) return error_at(name, "close object '" + excerpt(name) + "' takes no arguments");
    n.close = true;
    switch (head[0]) {
      case 'B': n.type = ObjectType::Ball; return ok_status();
      case 'P': n.type = ObjectType::Player; return ok_status();
      case 'F': n.type = ObjectType::Flag; return ok_status();
      case 'G': n.type = ObjectType::Goal; return ok_status();
      default: return error_at(name, "unknown object '" + excerpt(name) + "'");
    }
  }
  if (head == "b") {
    if (size != 1) return error_at(name, "ball name takes no arguments");
    n.type = ObjectType::Ball;
    return ok_status();
  }
  if (head == "p") {
    n.type = ObjectType::Player;
    if (size > 4) return error_at(name, "player name: too many fields");
    if (size >= 2) {
      const sexp::Value team = name[1];
      if (!team.is_string() && !team.is_atom()) return error_at(team, "player name: expected a team name");
      n.team = std::string(team.text());
      if (n.team.empty()) return error_at(team, "player name: empty team name");
    }
    if (size >= 3) {
      auto unum = name[2].as_int();
      if (!unum) return error_at(name[2], "player name: expected a uniform number, got '" + excerpt(name[2]) + "'");
      n.unum = *unum;
    }
    if (size == 4) {
      if (!name[3].is("goalie")) return error_at(name[3], "player name: expected 'goalie', got '" + excerpt(name[3]) + "'");
      n.goalie = true;
    }
    return ok_status();
  }
  if (head == "l") {
    n.type = ObjectType::Line;
    if (size != 2 || !name[1].is_atom()) return error_at(name, "line name: expected (l l|r|t|b)");
    auto id = line_from_string(name[1].text());
    if (!id) return error_at(name[1], "unknown line '" + excerpt(name[1]) + "'");
    n.line = *id;
    return ok_status();
  }
  if (head == "f" || head == "g") {
    n.type = head == "f" ? ObjectType::Flag : ObjectType::Goal;
    // Join the atoms with single spaces into a fixed buffer (no allocation) and look the name up.
    char buf[24];
    std::size_t len = 0;
    for (sexp::Value v = name.first(); v.valid(); v = v.next()) {
      if (!v.is_atom()) return error_at(v, "landmark name: unexpected '" + excerpt(v) + "'");
      const std::string_view t = v.text();
      if (len + t.size() + 1 > sizeof buf) return error_at(name, "unknown landmark '" + excerpt(name) + "'");
      if (len > 0) buf[len++] = ' ';
      for (char c : t) buf[len++] = c;
    }
    auto idx = landmark_index(std::string_view(buf, len));
    if (!idx) return error_at(name, "unknown landmark '" + excerpt(name) + "'");
    n.landmark = *idx;
    return ok_status();
  }
  return error_at(name, "unknown object '" + excerpt(name) + "'");
}

void ObjectName::append_to(std::string& out) const {
  if (close) {
    switch (type) {
      case ObjectType::Ball: out += "(B)"; return;
      case ObjectType::Player: out += "(P)"; return;
      case ObjectType::Flag: out += "(F)"; return;
      case ObjectType::Goal: out += "(G)"; return;
      case ObjectType::Line: break;
    }
  }
  switch (type) {
    case ObjectType::Ball: out += "(b)"; return;
    case ObjectType::Player:
      out += "(p";
      if (!team.empty()) {
        out.push_back(' ');
        append_quoted(out, team);
        if (unum) {
          out.push_back(' ');
          append_int(out, *unum);
          if (goalie) out += " goalie";
        }
      }
      out.push_back(')');
      return;
    case ObjectType::Flag:
    case ObjectType::Goal:
      out.push_back('(');
      if (landmark >= 0 && landmark < static_cast<int>(kLandmarks.size())) out += kLandmarks[landmark].name;
      else out += type == ObjectType::Flag ? "f" : "g";
      out.push_back(')');
      return;
    case ObjectType::Line:
      out += "(l ";
      out += line_name(line);
      out.push_back(')');
      return;
  }
}

}  // namespace fs::rcss
