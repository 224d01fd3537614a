#pragma once
// Where the process-level tests find fs_server and shared/: FS_BIN_DIR / FS_SHARED_DIR from cmake/FsTesting.cmake,
// and when a binary is run by hand without them the same rules: the test binary sits in build/bin next to
// fs_server, and shared/ is the sibling of the source tree (<source>/tests/data/../../../shared).

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs::server::testing {

inline std::string bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR")) return d;
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

inline std::string shared_dir() {
  if (const char* d = std::getenv("FS_SHARED_DIR"); d && std::filesystem::exists(d)) return d;
  if (const char* t = std::getenv("FS_TEST_DATA")) {
    auto p = std::filesystem::weakly_canonical(std::filesystem::path(t) / ".." / ".." / ".." / "shared");
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}

}  // namespace fs::server::testing
