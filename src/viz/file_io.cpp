#include "fs/viz/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

#include "fs/rcss/rcg_reader.h"

namespace fs::viz {

Result<std::string> read_text_file(const std::filesystem::path& path) {
  return rcss::read_maybe_gzipped(path.string());
}

Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  std::random_device rd;
  const std::filesystem::path tmp =
      path.string() + ".tmp" + std::to_string(rd() % 1000000);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot create '" + tmp.string() + "': " + std::strerror(errno)};
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return Error{"cannot write '" + tmp.string() + "'"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return Error{"cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message()};
  }
  return ok_status();
}

}  // namespace fs::viz
