// Files written whole or not at all: a temporary file in the same folder, then a rename.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace heptaplan {

// Where a long text goes piece by piece as it is made, so that it is never held whole: a page of
// fresh memory costs a page fault, ~10 us on a virtual machine (docs/benchmarks.md).
using TextSink = std::function<void(std::string_view)>;

// A file written in pieces to a temporary file beside it. Nothing appears under the file's own
// name until commit(); a file not committed leaves nothing behind.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file);  // std::runtime_error when it cannot be written
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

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
