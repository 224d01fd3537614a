#pragma once
/// @file
/// The project's only two macros. FS_DEMAND is always on; FS_ASSERT only in debug builds. Both abort with the
/// condition, file and line: they guard broken invariants, not bad caller input (return an error for that).

#include <cstdio>
#include <cstdlib>

namespace fs::internal {
[[noreturn]] inline void demand_failed(const char* cond, const char* file, int line) {
  std::fprintf(stderr, "FS_DEMAND failed: %s at %s:%d\n", cond, file, line);
  std::abort();
}
}  // namespace fs::internal

#define FS_DEMAND(cond) \
  ((cond) ? static_cast<void>(0) : ::fs::internal::demand_failed(#cond, __FILE__, __LINE__))

#ifdef NDEBUG
#define FS_ASSERT(cond) static_cast<void>(0)
#else
#define FS_ASSERT(cond) FS_DEMAND(cond)
#endif
