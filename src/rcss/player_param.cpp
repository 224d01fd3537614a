#include "fs/rcss/player_param.h"

#include "param_codec.h"

namespace fs::rcss {

Result<PlayerParam> PlayerParam::parse(std::string_view text) {
  return detail::parse_params<PlayerParam>(text, "player_param");
}

std::string PlayerParam::to_string() const { return detail::format_params(*this, "player_param"); }

}  // namespace fs::rcss
