// Files written whole or not at all: a temporary file in the same folder, then a rename.
#pragma once

#include <filesystem>
#include <string>

namespace heptaplan {

// `content` in a temporary file beside `file` (flushed to disk when `sync`); returns its path.
std::filesystem::path write_temporary(const std::filesystem::path& file, const std::string& content, bool sync = true);

// Writes `content` to `file` by way of a temporary file and a rename. Files that can be redrawn
// from result.json (the figures) pass sync = false: still atomic, just not flushed.
void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync = true);

}  // namespace heptaplan
