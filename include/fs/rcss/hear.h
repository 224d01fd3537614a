#pragma once
/// @file
/// `(hear T SENDER ...)` in all forms rcssserver 19 sends (src/audio.cpp, serializerplayerstdv*.cpp,
/// serializercoachstdv*.cpp):
///   `(hear T referee MSG)`, `(hear T self "MSG")`, `(hear T DIR our UNUM "MSG")`, `(hear T DIR opp "MSG")`,
///   partial-hearing `(hear T DIR our UNUM)` / `(hear T DIR opp)`, `(hear T online_coach_left|online_coach_right MSG)`,
///   trainer `(hear T coach MSG)`, the pre-v8 form `(hear T DIR "MSG")`, and the coach-side
///   `(hear T (p "TEAM" N [goalie]) "MSG")`.

#include <optional>
#include <string>
#include <string_view>

#include "fs/common/result.h"

namespace fs::rcss {

namespace sexp { class Value; }

struct Hear {
  enum class Sender {
    Referee,           ///< `referee`; message = play mode name or event (goal_l_1, half_time, yellow_card_l_5, ...)
    Self,              ///< `self`
    Our,               ///< teammate: dir + unum
    Opp,               ///< opponent: dir
    Direction,         ///< pre-v8 player message: dir only
    OnlineCoachLeft,   ///< `online_coach_left`
    OnlineCoachRight,  ///< `online_coach_right`
    Trainer,           ///< `coach` (the offline coach)
    Player,            ///< coach-side: `(p "TEAM" N [goalie])`
  };
  /// How the message text was written: bare atom, quoted string, or a nested list (clang / freeform).
  enum class Form { Bare, Quoted, List };

  int time = 0;
  Sender sender = Sender::Referee;
  std::optional<double> dir;   ///< Our/Opp/Direction: speaker direction relative to the listener's body, deg
  std::optional<int> unum;     ///< Our (when known), Player
  std::string team;            ///< Player: team name
  bool goalie = false;         ///< Player: goalie marker
  std::optional<std::string> message;  ///< absent in the partial-hearing forms
  Form form = Form::Bare;      ///< spelling of `message` (List: the full list text, e.g. `(freeform "hi")`)

  static Result<Hear> parse(std::string_view text);
  static Result<Hear> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const Hear&) const = default;
};

}  // namespace fs::rcss
