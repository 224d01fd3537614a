#include "fs/assign/mark_weights.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs::assign {

namespace {
constexpr const char* kFormat = "fs-mark-weights";
constexpr int kVersion = 1;
}  // namespace

Status MarkWeights::validate() const {
  const auto a = to_array();
  for (int i = 0; i < kSize; ++i)
    if (!std::isfinite(a[i]))
      return Error{std::string("MarkWeights.") + kNames[i] + " = " + std::to_string(a[i]) +
                   ": must be finite"};
  return ok_status();
}

Result<MarkWeights> parse_mark_weights(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{source + ": not valid JSON: " + e.what(), static_cast<long>(e.byte)};
  }
  if (!j.is_object()) return Error{source + ": top level must be a JSON object"};
  for (const auto& [key, value] : j.items())
    if (key != "format" && key != "version" && key != "weights" && key != "comment")
      return Error{source + ": unknown field '" + key + "'"};
  if (!j.contains("format") || j["format"] != kFormat)
    return Error{source + ": field 'format' must be \"" + kFormat + "\""};
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != kVersion)
    return Error{source + ": field 'version' must be " + std::to_string(kVersion)};
  if (j.contains("comment") && !j["comment"].is_string())
    return Error{source + ": field 'comment' must be a string"};
  if (!j.contains("weights") || !j["weights"].is_object())
    return Error{source + ": missing object field 'weights'"};
  const auto& w = j["weights"];
  for (const auto& [key, value] : w.items()) {
    bool known = false;
    for (const char* name : MarkWeights::kNames) known = known || key == name;
    if (!known) return Error{source + ": unknown field 'weights." + key + "'"};
  }
  std::array<double, MarkWeights::kSize> a{};
  for (int i = 0; i < MarkWeights::kSize; ++i) {
    const char* name = MarkWeights::kNames[i];
    if (!w.contains(name)) return Error{source + ": missing field 'weights." + name + "'"};
    if (!w[name].is_number()) return Error{source + ": field 'weights." + name + "' must be a number"};
    a[i] = w[name].get<double>();
  }
  return MarkWeights::from_array(a);  // JSON has no NaN/inf literals, so the numbers are finite
}

std::string to_json_text(const MarkWeights& w, const std::string& comment) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  nlohmann::ordered_json weights;
  const auto a = w.to_array();
  for (int i = 0; i < MarkWeights::kSize; ++i) weights[MarkWeights::kNames[i]] = a[i];
  j["weights"] = weights;
  if (!comment.empty()) j["comment"] = comment;
  return j.dump(2) + "\n";
}

std::string to_weight_list(const MarkWeights& w) {
  std::string out;
  char buf[40];
  for (double v : w.to_array()) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    if (!out.empty()) out += ',';
    out += buf;
  }
  return out;
}

Result<MarkWeights> parse_mark_weight_list(const std::string& text) {
  std::array<double, MarkWeights::kSize> a{};
  std::size_t start = 0;
  for (int i = 0; i < MarkWeights::kSize; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((comma == std::string::npos) != (i == MarkWeights::kSize - 1))
      return Error{"weight list '" + text + "': expected " + std::to_string(MarkWeights::kSize) +
                   " comma-separated numbers (" + MarkWeights::kNames[0] + ", ..., " +
                   MarkWeights::kNames[MarkWeights::kSize - 1] + ")"};
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    a[i] = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size())
      return Error{"weight list '" + text + "': " + MarkWeights::kNames[i] + " = '" + item + "' is not a number"};
    start = comma + 1;
  }
  const MarkWeights w = MarkWeights::from_array(a);
  if (auto s = w.validate(); !s.ok()) return Error{"weight list '" + text + "': " + s.error().message};
  return w;
}

Result<MarkWeights> load_mark_weights(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"mark weights '" + path + "': cannot open: " + std::strerror(errno)};
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_mark_weights(ss.str(), "mark weights '" + path + "'");
}

Status write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot create '" + tmp + "': " + std::strerror(errno)};
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return Error{"cannot write '" + tmp + "'"};
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return Error{"cannot rename '" + tmp + "' to '" + path + "': " + why};
  }
  return ok_status();
}

Status save_mark_weights(const MarkWeights& w, const std::string& path, const std::string& comment) {
  if (auto s = w.validate(); !s.ok()) return s;
  return write_file_atomically(path, to_json_text(w, comment));
}

}  // namespace fs::assign
