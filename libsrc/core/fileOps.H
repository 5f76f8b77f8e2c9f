// File operations that never leave a half-written result behind.
// writeFileAtomic writes `path` through a hidden sibling and renames it into place
// (rename(2) is atomic on one file system), so a reader or a kill -9 sees either the old
// file or the complete new one.
#pragma once

#include <filesystem>
#include <string>

namespace packFoam
{

namespace fs = std::filesystem;

// Write `content` to `path` atomically (hidden sibling + fsync + rename).
void writeFileAtomic(const fs::path& path, const std::string& content);

// Whole file as a string; FatalError naming the file if it cannot be read.
std::string readFile(const fs::path& path);

// Expand $VAR / ${VAR} environment variables in a path-like string.
std::string expandEnv(const std::string& text);

} // namespace packFoam
