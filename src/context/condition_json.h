#pragma once
// Private to fs_context: the JSON side of conditions (keeps nlohmann out of the public headers).

#include <nlohmann/json.hpp>
#include <string>

#include "fs/context/condition.h"

namespace fs::context::detail {

/// Parses `j` as a condition; errors start with `path` (e.g. "transitions[2] (a -> b): when.all[1]").
Result<Condition> parse_condition(const nlohmann::json& j, const std::string& path);

}  // namespace fs::context::detail
