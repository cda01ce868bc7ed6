// Files written whole or not at all: a temporary file in the same folder, then a rename.
#pragma once

#include "io/text_sink.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace heptaplan {

// A file written in pieces to a temporary file beside it. Nothing appears under the file's own
// name until commit(); a file not committed leaves nothing behind.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file);  // std::runtime_error when it cannot be written
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  const std::filesystem::path& file() const { return file_; }
  void write(std::string_view text);
  TextSink sink() {
    return [this](std::string_view text) { write(text); };
  }
  // Completes the temporary file, flushed to disk when `sync`; std::runtime_error if any write failed.
  void finish(bool sync = true);
  // Renames the completed temporary file over the file.
  void commit();

 private:
  std::filesystem::path file_, temporary_;
  std::FILE* stream_ = nullptr;
  bool failed_ = false, finished_ = false, committed_ = false;
};

// Writes `content` to `file` by way of a temporary file and a rename. Files that can be redrawn
// from result.json (the figures) pass sync = false: still atomic, just not flushed.
void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync = true);

}  // namespace heptaplan
