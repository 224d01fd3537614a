#include "fs/rcss/server_param.h"

#include "param_codec.h"

namespace fs::rcss {

Result<ServerParam> ServerParam::parse(std::string_view text) {
  return detail::parse_params<ServerParam>(text, "server_param");
}

std::string ServerParam::to_string() const { return detail::format_params(*this, "server_param"); }

}  // namespace fs::rcss
