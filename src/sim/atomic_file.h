#pragma once
// Streamed output that only appears under its final name when complete: writes go to "<path>.part", commit()
// flushes, closes and renames. Destroying an uncommitted file commits what was written (every record is a
// whole line), so a tool that stops early still leaves a valid, shorter file and never a half-written one.

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "fs/common/result.h"

namespace fs::sim::detail {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& o) noexcept { *this = std::move(o); }
  AtomicFile& operator=(AtomicFile&& o) noexcept {
    if (this != &o) {
      static_cast<void>(commit());
      f_ = o.f_;
      path_ = std::move(o.path_);
      o.f_ = nullptr;
    }
    return *this;
  }
  ~AtomicFile() { static_cast<void>(commit()); }

  Status open(const std::string& path) {
    path_ = path;
    f_ = std::fopen(part().c_str(), "wb");
    if (!f_) return Error{"cannot open " + part() + " for writing"};
    std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
    return ok_status();
  }
  bool is_open() const { return f_ != nullptr; }
  void write(std::string_view s) {
    if (f_) std::fwrite(s.data(), 1, s.size(), f_);
  }
  Status commit() {
    if (!f_) return ok_status();
    const bool bad = std::ferror(f_) != 0;
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (bad || !closed) return Error{"write error on " + part()};
    if (std::rename(part().c_str(), path_.c_str()) != 0) return Error{"cannot rename " + part() + " to " + path_};
    return ok_status();
  }
  const std::string& path() const { return path_; }

 private:
  std::string part() const { return path_ + ".part"; }
  std::FILE* f_ = nullptr;
  std::string path_;
};

/// Appends `v` as C++ iostreams print a double by default (%.6g: 6 significant digits, no trailing zeros).
void append_g(std::string& out, double v);
/// rcssserver's Quantize(v, q) = rint(v / q) * q.
inline double quantize(double v, double q) { return std::rint(v / q) * q; }
void append_int(std::string& out, long v);

}  // namespace fs::sim::detail
