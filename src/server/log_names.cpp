#include "fs/server/log_names.h"

#include <array>

namespace fs::server {

std::string join_path(std::string_view dir, std::string_view name) {
  if (dir.empty()) return std::string(name);
  std::string out(dir);
  if (out.back() != '/') out.push_back('/');
  out += name;
  return out;
}

std::string final_log_name(bool fixed, std::string_view fixed_name, bool dated, std::string_view date_format,
                           const std::tm& start, std::string_view left, int left_score, std::string_view right,
                           int right_score, std::string_view ext) {
  if (fixed) return std::string(fixed_name) + std::string(ext);
  std::string name;
  if (dated) {
    std::array<char, 128> buf{};
    const std::string fmt(date_format);
    const std::size_t n = std::strftime(buf.data(), buf.size(), fmt.c_str(), &start);
    name.assign(buf.data(), n);
  }
  name += left.empty() ? std::string("null") : std::string(left);
  name += "_" + std::to_string(left_score) + "-vs-";
  name += right.empty() ? std::string("null") : std::string(right);
  name += "_" + std::to_string(right_score);
  return name + std::string(ext);
}

}  // namespace fs::server
