#pragma once
/// @file
/// Stamina policy on rcssserver 19's stamina model (src/player.cpp updateStamina, facts in
/// team-skills-facts.md section 8): a dash costs its power; while stamina <= recover_dec_thr x stamina_max the
/// recovery drops by 0.002 per cycle **for the rest of the half** (and effort by 0.005); each cycle stamina
/// regains recovery x stamina_inc_max from a capacity of 130600 per match. So a dash must never take stamina
/// below the recovery threshold except for decisive actions, positioning cruises near 1.7 x stamina_inc_max,
/// and a tired player (hysteresis: on below 50 %, off above 70 % of stamina_max) only jogs.

#include "fs/rcss/server_param.h"
#include "fs/world/percepts.h"

namespace fs::agent {

struct StaminaPolicyOptions {
  /// Stamina kept above recover_dec_thr x stamina_max by this margin (a dash never eats into it unless
  /// decisive), so the permanent recovery loss never starts.
  double reserve_margin = 100.0;
  /// Recover mode starts below this share of stamina_max ...
  double recover_on = 0.5;
  /// ... and ends above this share (hysteresis: no flapping around one threshold).
  double recover_off = 0.7;
  /// Positioning cruise power = this x stamina_inc_max x recovery (~76 for the default type): what the
  /// regeneration pays back over a run of dashes with the decay in between.
  double cruise_factor = 1.7;
  /// Power while in recover mode = recovery x stamina_inc_max - this (a slow jog that still regains stamina).
  double recover_jog_offset = 25.0;
  /// Capacity budget: when the capacity left per remaining cycle falls below this (stamina per cycle), cruise
  /// power is scaled down in proportion (never below `min_cruise`), so the team does not run dry before the
  /// end (130600 / 6000 = 21.8 per cycle on average).
  double capacity_per_cycle = 20.0;
  double min_cruise = 30.0;

  /// True when the shares are ordered (0 < recover_on < recover_off <= 1) and nothing is negative.
  bool valid() const { return reserve_margin >= 0.0 && recover_on > 0.0 && recover_on < recover_off &&
                              recover_off <= 1.0 && cruise_factor > 0.0 && recover_jog_offset >= 0.0; }
};

/// How urgent a dash is; decides the power before the stamina cap.
enum class DashNeed {
  Recover,   ///< nothing to do: stand or jog
  Cruise,    ///< ordinary positioning
  Hurry,     ///< positioning that matters now (defender behind the ball near our goal, goalie off its line)
  Full,      ///< chase / press / goalie reaction: full power, still above the recovery threshold
  Decisive,  ///< a shot to stop or a ball to win in front of our goal: may spend the reserve
};

class StaminaPolicy {
 public:
  explicit StaminaPolicy(StaminaPolicyOptions options = {}) : options_(options) {}

  /// Call once per cycle with the sense_body stamina; keeps the recover-mode hysteresis, the recovery estimate
  /// (not in sense_body: rebuilt from the server rule, reset at each half start) and the capacity estimate
  /// (what this cycle regenerated = stamina now - (stamina last cycle - `last_dash_cost`)).
  /// `cycles_left`: cycles left in the match (regular time), for the capacity budget.
  void update(double stamina, const rcss::ServerParam& sp, bool half_started, double last_dash_cost = 0.0,
              int cycles_left = -1);

  /// Power for a dash of the given need, capped so that stamina stays above the reserve (except Decisive).
  double dash_power(DashNeed need, double stamina, const rcss::ServerParam& sp,
                    const world::PlayerTypeParams& type) const;

  /// Largest power whose cost keeps stamina (after this cycle's regeneration) above `floor`.
  static double safe_power(double wanted, double stamina, double floor, double regen);

  /// The stamina a dash must not cross: recover_dec_thr x stamina_max + reserve_margin.
  double reserve(const rcss::ServerParam& sp) const;

  bool recovering() const { return recovering_; }
  /// Estimated stamina capacity left (stamina_capacity at the start).
  double capacity() const { return capacity_; }
  /// Estimated recovery (1 at a half start, - 0.002 per cycle spent at or below the threshold).
  double recovery() const { return recovery_; }
  const StaminaPolicyOptions& options() const { return options_; }

 private:
  StaminaPolicyOptions options_;
  bool recovering_ = false;
  double recovery_ = 1.0;
  double capacity_ = -1.0;      // < 0 until the first update
  double last_stamina_ = -1.0;  // < 0 until the first update
  double budget_scale_ = 1.0;   // cruise scale from the capacity budget
};

}  // namespace fs::agent
