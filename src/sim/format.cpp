// Number formatting shared by the log writers (allocation-free when the output string has capacity).
#include <charconv>

#include "atomic_file.h"

namespace fs::sim::detail {

void append_g(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace fs::sim::detail
