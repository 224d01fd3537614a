#include "fs/agent/body_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fs::agent {

namespace {

// Six significant digits are more than the server resolves (it rounds dash dirs to 1 deg, positions to mm).
std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string BodyCommand::to_string() const {
  switch (kind) {
    case Kind::None: return {};
    case Kind::Turn: return "(turn " + num(std::clamp(a, -180.0, 180.0)) + ")";
    case Kind::Dash: return "(dash " + num(std::clamp(a, 0.0, 100.0)) + " " + num(normalize_deg(b)) + ")";
    case Kind::Kick: return "(kick " + num(std::clamp(a, 0.0, 100.0)) + " " + num(normalize_deg(b)) + ")";
    case Kind::Move: return "(move " + num(a) + " " + num(b) + ")";
    case Kind::Catch: return "(catch " + num(std::clamp(normalize_deg(a), -90.0, 90.0)) + ")";
    case Kind::Tackle: return "(tackle " + num(normalize_deg(a)) + ")";
  }
  return {};
}

std::string CycleCommands::to_string() const {
  std::string s = body.to_string();
  if (turn_neck) s += "(turn_neck " + num(std::clamp(*turn_neck, -180.0, 180.0)) + ")";
  if (change_view) s += "(change_view " + *change_view + ")";
  if (say) s += "(say " + *say + ")";
  if (done) s += "(done)";
  return s;
}

}  // namespace fs::agent
