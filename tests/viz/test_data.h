#pragma once
// Locates the project's fixtures (tests/data/viz) via FS_TEST_DATA, set by ctest (cmake/FsTesting.cmake).
#include <cstdlib>
#include <filesystem>

namespace fs::viz::test {
inline std::filesystem::path data_dir() {
  const char* d = std::getenv("FS_TEST_DATA");
  return std::filesystem::path(d ? d : "tests/data") / "viz";
}
}  // namespace fs::viz::test
