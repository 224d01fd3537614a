#pragma once
// Test helper: reading rcssserver capture files (lines `[TAG] RECV [PORT] MESSAGE`) and plain message lists.

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace fs::rcss::testing {

struct CapturedLine {
  int line_no = 0;
  std::string message;
};

/// The server->client messages (`RECV` lines) of a capture file, or nullopt if it cannot be opened.
inline std::optional<std::vector<CapturedLine>> read_recv_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::vector<CapturedLine> out;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    const auto recv = line.find("RECV ");
    if (recv == std::string::npos || recv > 16) continue;
    const auto open = line.find('(', recv);
    if (open == std::string::npos) continue;
    out.push_back({no, line.substr(open)});
  }
  return out;
}

/// Non-empty, non-comment lines of a plain message file.
inline std::optional<std::vector<CapturedLine>> read_message_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::vector<CapturedLine> out;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    out.push_back({no, line});
  }
  return out;
}

inline std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return std::nullopt;
  return std::string(v);
}

/// A file of the rcss test fixtures: $FS_TEST_DATA/rcss/NAME (tests/data/rcss/NAME from the source root).
inline std::string data_file(const char* name) {
  auto dir = env("FS_TEST_DATA");
  return (dir ? *dir : std::string("tests/data")) + "/rcss/" + name;
}

}  // namespace fs::rcss::testing
