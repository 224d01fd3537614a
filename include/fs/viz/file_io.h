#pragma once
/// @file
/// File helpers for the viewer tools: read a (possibly gzip'd) text file, write a file atomically.

#include <filesystem>
#include <string>
#include <string_view>

#include "fs/common/result.h"

namespace fs::viz {

/// Whole contents of `path`; gzip'd files (.rcg.gz, detected by content, not name) are inflated via zlib.
Result<std::string> read_text_file(const std::filesystem::path& path);

/// Writes `bytes` to `path` via a temporary file in the same directory and a rename, so readers see either the
/// old file or the complete new one, never a half-written file. The temporary is removed on failure.
Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace fs::viz
