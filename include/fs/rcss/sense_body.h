#pragma once
/// @file
/// `(sense_body T ...)`, the v19 form (rcssserver src/bodysender.cpp); older versions' shorter forms parse too
/// (sections missing in them are nullopt).

#include <optional>
#include <string>
#include <string_view>

#include "fs/common/result.h"
#include "fs/rcss/play_mode.h"
#include "fs/rcss/types.h"

namespace fs::rcss {

namespace sexp { class Value; }

struct SenseBody {
  /// `(arm (movable N) (expires N) (target DIST DIR) (count N))`
  struct Arm {
    int movable = 0;           ///< cycles until the arm can point again
    int expires = 0;           ///< cycles until the current point expires
    double target_dist = 0.0;  ///< pointed target distance, m
    double target_dir = 0.0;   ///< pointed target direction, deg (relative to the body as the server reports it)
    int count = 0;             ///< executed pointto commands
    bool operator==(const Arm&) const = default;
  };
  /// `(focus (target none|SIDE UNUM) (count N))`: attentionto target (absolute side letters).
  struct Focus {
    Side side = Side::Neutral;  ///< Neutral = `none`
    int unum = 0;
    int count = 0;              ///< executed attentionto commands
    bool operator==(const Focus&) const = default;
  };
  /// `(tackle (expires N) (count N))`
  struct Tackle {
    int expires = 0;  ///< cycles the player stays frozen after a tackle
    int count = 0;
    bool operator==(const Tackle&) const = default;
  };
  /// `(collision none|(ball)|(player)|(post)...)`: overlaps in the last step.
  struct Collision {
    bool ball = false;
    bool player = false;
    bool post = false;
    bool operator==(const Collision&) const = default;
  };
  /// `(foul (charged N) (card none|yellow|red))`
  struct Foul {
    int charged = 0;  ///< cycles frozen by a foul
    Card card = Card::None;
    bool operator==(const Foul&) const = default;
  };

  int time = 0;
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0.0;
  double effort = 0.0;
  std::optional<double> stamina_capacity;  ///< v13+
  double speed_amount = 0.0;               ///< |velocity|, m/cycle (rounded to 0.01 by the server)
  double speed_dir = 0.0;                  ///< velocity direction relative to the head, deg
  double head_angle = 0.0;                 ///< neck angle relative to the body, deg
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_count = 0, move = 0, change_view = 0;
  std::optional<int> change_focus;         ///< v18+
  std::optional<Arm> arm;                  ///< v8+
  std::optional<Focus> focus;              ///< v8+
  std::optional<Tackle> tackle;            ///< v12+
  std::optional<Collision> collision;      ///< v12+
  std::optional<Foul> foul;                ///< v14+
  std::optional<double> focus_point_dist;  ///< v18+ `(focus_point DIST DIR)`, m
  std::optional<double> focus_point_dir;   ///< deg

  static Result<SenseBody> parse(std::string_view text);
  /// From an already-read `(sense_body ...)` list.
  static Result<SenseBody> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const SenseBody&) const = default;
};

}  // namespace fs::rcss
