#include "fs/agent/stamina_policy.h"

#include <algorithm>

namespace fs::agent {

void StaminaPolicy::update(double stamina, const rcss::ServerParam& sp, bool half_started, double last_dash_cost,
                           int cycles_left) {
  if (half_started) recovery_ = sp.recover_init;
  if (capacity_ < 0.0) capacity_ = sp.stamina_capacity;
  if (last_stamina_ >= 0.0) {
    // rcssserver updateStamina: the regeneration comes out of the capacity.
    const double gain = stamina - (last_stamina_ - last_dash_cost);
    if (gain > 0.0 && gain <= sp.stamina_inc_max * 1.5) capacity_ = std::max(0.0, capacity_ - gain);
  }
  last_stamina_ = stamina;
  budget_scale_ = 1.0;
  if (cycles_left > 0 && sp.stamina_capacity > 0.0)
    budget_scale_ = std::clamp(capacity_ / cycles_left / options_.capacity_per_cycle, 0.0, 1.0);
  // rcssserver updateStamina: below recover_dec_thr the recovery decays, permanently for the half.
  if (stamina <= sp.recover_dec_thr * sp.stamina_max) recovery_ = std::max(sp.recover_min, recovery_ - sp.recover_dec);
  if (stamina < options_.recover_on * sp.stamina_max) recovering_ = true;
  else if (stamina > options_.recover_off * sp.stamina_max) recovering_ = false;
}

double StaminaPolicy::reserve(const rcss::ServerParam& sp) const {
  return sp.recover_dec_thr * sp.stamina_max + options_.reserve_margin;
}

double StaminaPolicy::safe_power(double wanted, double stamina, double floor, double regen) {
  // Stamina after the dash and this cycle's regeneration: stamina - power + regen > floor.
  return std::clamp(std::min(wanted, stamina + regen - floor), 0.0, wanted);
}

double StaminaPolicy::dash_power(DashNeed need, double stamina, const rcss::ServerParam& sp,
                                 const world::PlayerTypeParams& type) const {
  const double inc = type.stamina_inc_max * recovery_;
  double wanted = sp.max_dash_power;
  switch (need) {
    case DashNeed::Recover: wanted = std::max(0.0, inc - options_.recover_jog_offset); break;
    case DashNeed::Cruise:
      wanted = recovering_ ? std::max(0.0, inc - options_.recover_jog_offset)
                           : std::min(sp.max_dash_power, options_.cruise_factor * inc);
      if (budget_scale_ < 1.0) wanted = std::max(std::min(wanted, options_.min_cruise), wanted * budget_scale_);
      break;
    case DashNeed::Hurry:
      wanted = recovering_ ? std::min(sp.max_dash_power, options_.cruise_factor * inc) : sp.max_dash_power;
      break;
    case DashNeed::Full:
    case DashNeed::Decisive: wanted = sp.max_dash_power; break;
  }
  if (need == DashNeed::Decisive) return wanted;  // the extra_stamina still softens an empty tank
  return safe_power(wanted, stamina, reserve(sp), inc);
}

}  // namespace fs::agent
