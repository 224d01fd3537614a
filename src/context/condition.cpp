#include "fs/context/condition.h"

#include <cmath>
#include <limits>

#include "condition_json.h"

namespace fs::context {

BallControl ball_control_from_intercept(int our_cycles, int their_cycles, int margin) {
  constexpr int kNever = std::numeric_limits<int>::max() / 2;
  const int ours = our_cycles < 0 ? kNever : our_cycles;
  const int theirs = their_cycles < 0 ? kNever : their_cycles;
  if (ours == kNever && theirs == kNever) return BallControl::Contested;
  if (ours + margin <= theirs) return BallControl::Ours;
  if (theirs + margin <= ours) return BallControl::Theirs;
  return BallControl::Contested;
}

Condition Condition::always() { return Condition{}; }

Condition Condition::all(std::vector<Condition> children) {
  Condition c;
  c.kind_ = Kind::All;
  c.children_ = std::move(children);
  return c;
}

Condition Condition::any(std::vector<Condition> children) {
  Condition c;
  c.kind_ = Kind::Any;
  c.children_ = std::move(children);
  return c;
}

Condition Condition::negate(Condition child) {
  Condition c;
  c.kind_ = Kind::Not;
  c.children_.push_back(std::move(child));
  return c;
}

Condition Condition::play_mode(ModeSet when_left, ModeSet when_right) {
  Condition c;
  c.kind_ = Kind::PlayMode;
  c.when_left_ = when_left;
  c.when_right_ = when_right;
  return c;
}

Condition Condition::ball_control(unsigned mask) {
  Condition c;
  c.kind_ = Kind::BallControl;
  c.mask_ = mask;
  return c;
}

Condition Condition::number(NumberField field, double lo, bool lo_inclusive, double hi, bool hi_inclusive) {
  Condition c;
  c.kind_ = Kind::Number;
  c.field_ = field;
  c.lo_ = lo;
  c.hi_ = hi;
  c.lo_inclusive_ = lo_inclusive;
  c.hi_inclusive_ = hi_inclusive;
  return c;
}

Condition Condition::broke_through(bool value) {
  Condition c;
  c.kind_ = Kind::BrokeThrough;
  c.flag_ = value;
  return c;
}

bool Condition::holds(const GameState& s) const {
  switch (kind_) {
    case Kind::Always:
      return true;
    case Kind::All:
      for (const auto& c : children_)
        if (!c.holds(s)) return false;
      return true;
    case Kind::Any:
      for (const auto& c : children_)
        if (c.holds(s)) return true;
      return false;
    case Kind::Not:
      return !children_.front().holds(s);
    case Kind::PlayMode: {
      const auto m = static_cast<std::size_t>(s.play_mode);
      if (m >= when_left_.size()) return false;
      return s.our_side == rcss::Side::Right ? when_right_.test(m) : when_left_.test(m);
    }
    case Kind::BallControl:
      return (mask_ >> static_cast<unsigned>(s.ball_control)) & 1u;
    case Kind::Number: {
      double v = 0.0;
      switch (field_) {
        case NumberField::BallX:
          v = s.ball.x;
          break;
        case NumberField::BallY:
          v = s.ball.y;
          break;
        case NumberField::BallAbsY:
          v = std::abs(s.ball.y);
          break;
        case NumberField::ScoreDiff:
          v = s.score_diff;
          break;
        case NumberField::Time:
          v = s.time;
          break;
      }
      const bool lo_ok = lo_inclusive_ ? v >= lo_ : v > lo_;
      const bool hi_ok = hi_inclusive_ ? v <= hi_ : v < hi_;
      return lo_ok && hi_ok;
    }
    case Kind::BrokeThrough:
      return s.opponent_broke_through == flag_;
  }
  return false;
}

bool Condition::mentions_play_mode() const {
  if (kind_ == Kind::PlayMode) return true;
  for (const auto& c : children_)
    if (c.mentions_play_mode()) return true;
  return false;
}

bool resolve_play_mode_name(const std::string& name, Condition::ModeSet& when_left,
                            Condition::ModeSet& when_right) {
  if (auto m = rcss::play_mode_from_string(name)) {
    when_left.set(static_cast<std::size_t>(*m));
    when_right.set(static_cast<std::size_t>(*m));
    return true;
  }
  auto ends_with = [&](std::string_view suffix) {
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const bool ours = ends_with("_ours"), theirs = ends_with("_theirs");
  if (!ours && !theirs) return false;
  const std::string base = name.substr(0, name.size() - (ours ? 5 : 7));
  const auto left = rcss::play_mode_from_string(base + "_l"),
             right = rcss::play_mode_from_string(base + "_r");
  if (!left || !right) return false;
  // We are left: "_ours" is the _l mode; we are right: it is the _r mode.
  when_left.set(static_cast<std::size_t>(ours ? *left : *right));
  when_right.set(static_cast<std::size_t>(ours ? *right : *left));
  return true;
}

namespace detail {

namespace {
const char* const kKeys =
    "all, any, not, playmode, ball_control, ball_x, ball_y, ball_abs_y, score_diff, time, broke_through";

Result<NumberField> number_field(const std::string& key) {
  if (key == "ball_x") return NumberField::BallX;
  if (key == "ball_y") return NumberField::BallY;
  if (key == "ball_abs_y") return NumberField::BallAbsY;
  if (key == "score_diff") return NumberField::ScoreDiff;
  if (key == "time") return NumberField::Time;
  return Error{"not a number field"};
}
}  // namespace

Result<Condition> parse_condition(const nlohmann::json& j, const std::string& path) {
  if (j.is_boolean()) {
    if (j.get<bool>()) return Condition::always();
    return Condition::negate(Condition::always());
  }
  if (!j.is_object() || j.size() != 1)
    return Error{path + ": a condition must be true, false or an object with exactly one key (" + kKeys +
                 ")"};
  const std::string key = j.begin().key();
  const nlohmann::json& v = j.begin().value();
  const std::string here = path + "." + key;

  if (key == "all" || key == "any") {
    if (!v.is_array() || v.empty()) return Error{here + ": must be a non-empty array of conditions"};
    std::vector<Condition> children;
    for (std::size_t i = 0; i < v.size(); ++i) {
      auto c = parse_condition(v[i], here + "[" + std::to_string(i) + "]");
      if (!c.ok()) return c.error();
      children.push_back(std::move(*c));
    }
    return key == "all" ? Condition::all(std::move(children)) : Condition::any(std::move(children));
  }
  if (key == "not") {
    auto c = parse_condition(v, here);
    if (!c.ok()) return c.error();
    return Condition::negate(std::move(*c));
  }
  if (key == "playmode") {
    if (!v.is_array() || v.empty()) return Error{here + ": must be a non-empty array of play-mode names"};
    Condition::ModeSet left, right;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string()) return Error{here + "[" + std::to_string(i) + "]: must be a string"};
      const std::string name = v[i].get<std::string>();
      if (!resolve_play_mode_name(name, left, right))
        return Error{
            here + "[" + std::to_string(i) + "]: unknown play mode '" + name +
            "' (an rcssserver name such as play_on or kick_in_l, or one with _ours/_theirs for _l/_r)"};
    }
    return Condition::play_mode(left, right);
  }
  if (key == "ball_control") {
    if (!v.is_array() || v.empty())
      return Error{here + ": must be a non-empty array of ours, theirs, contested"};
    unsigned mask = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string name = v[i].is_string() ? v[i].get<std::string>() : std::string();
      if (name == "ours")
        mask |= 1u << static_cast<unsigned>(BallControl::Ours);
      else if (name == "theirs")
        mask |= 1u << static_cast<unsigned>(BallControl::Theirs);
      else if (name == "contested")
        mask |= 1u << static_cast<unsigned>(BallControl::Contested);
      else
        return Error{here + "[" + std::to_string(i) + "]: unknown ball control " + v[i].dump() +
                     " (expected ours, theirs, contested)"};
    }
    return Condition::ball_control(mask);
  }
  if (key == "broke_through") {
    if (!v.is_boolean()) return Error{here + ": must be true or false"};
    return Condition::broke_through(v.get<bool>());
  }
  if (auto field = number_field(key); field.ok()) {
    if (!v.is_object() || v.empty())
      return Error{here + ": must be an object of comparisons (gt, ge, lt, le)"};
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    bool lo_inc = false, hi_inc = false;
    for (const auto& [op, bound] : v.items()) {
      if (!bound.is_number()) return Error{here + "." + op + ": must be a number"};
      const double b = bound.get<double>();
      if (op == "gt") {
        lo = b;
        lo_inc = false;
      } else if (op == "ge") {
        lo = b;
        lo_inc = true;
      } else if (op == "lt") {
        hi = b;
        hi_inc = false;
      } else if (op == "le") {
        hi = b;
        hi_inc = true;
      } else
        return Error{here + ": unknown comparison '" + op + "' (expected gt, ge, lt, le)"};
    }
    if (v.contains("gt") && v.contains("ge")) return Error{here + ": both gt and ge given"};
    if (v.contains("lt") && v.contains("le")) return Error{here + ": both lt and le given"};
    if (lo > hi) return Error{here + ": empty range (lower bound above upper bound)"};
    return Condition::number(*field, lo, lo_inc, hi, hi_inc);
  }
  return Error{path + ": unknown condition '" + key + "' (expected one of " + kKeys + ")"};
}

}  // namespace detail

Result<Condition> parse_condition_text(const std::string& json_text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{path + ": not valid JSON: " + e.what(), static_cast<long>(e.byte)};
  }
  return detail::parse_condition(j, path);
}

}  // namespace fs::context
