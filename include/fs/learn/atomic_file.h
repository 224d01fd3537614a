#pragma once
/// @file
/// File helpers for the learn tools: whole-file read, and atomic write (temp file in the same directory, then
/// rename) so that a failed write never leaves a half-written output.

#include <string>

#include "fs/common/result.h"

namespace fs::learn {

/// Reads a whole file; error names the path.
Result<std::string> read_file(const std::string& path);
/// Writes `data` to `path` atomically: `path.tmp.<pid>` is written, flushed and renamed over `path`.
Status write_file_atomic(const std::string& path, const std::string& data);

}  // namespace fs::learn
