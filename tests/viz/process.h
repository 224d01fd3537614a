#pragma once
// Test helpers: run a shell command, locate binaries and a scratch directory.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace fs::viz::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
};

inline RunResult run(const std::string& command) {
  RunResult r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 65536> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// FS_BIN_DIR when set, else the test binary's own folder (CMake puts tests and apps into one bin/).
inline std::filesystem::path bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR"); d && *d) return d;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("build/bin") : self.parent_path();
}

inline std::filesystem::path scratch_dir(const std::string& tag) {
  std::string tmpl = (std::filesystem::temp_directory_path() / ("fs_viz_" + tag + "_XXXXXX")).string();
  if (mkdtemp(tmpl.data()) == nullptr) return {};
  return tmpl;
}

}  // namespace fs::viz::test
