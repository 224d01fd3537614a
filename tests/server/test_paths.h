#pragma once
// Where the process-level tests find shared/: FS_SHARED_DIR from cmake/FsTesting.cmake, and when a binary is run
// by hand without it the same rule: shared/ is the sibling of the source tree (<source>/tests/data/../../../shared).
// (Binaries: bin_dir() in tests/support/child_process.h.)

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs::server::testing {

inline std::string shared_dir() {
  if (const char* d = std::getenv("FS_SHARED_DIR"); d && std::filesystem::exists(d)) return d;
  if (const char* t = std::getenv("FS_TEST_DATA")) {
    auto p = std::filesystem::weakly_canonical(std::filesystem::path(t) / ".." / ".." / ".." / "shared");
    if (std::filesystem::exists(p)) return p.string();
  }
  return {};
}

}  // namespace fs::server::testing
