#include "io/atomic_file.hpp"

#include <unistd.h>
#include <stdexcept>
#include <system_error>

namespace heptaplan {
namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& file) {
  std::string name = ".";
  name.append(file.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  return file.parent_path() / name;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)), temporary_(temporary_beside(file_)) {
  stream_ = std::fopen(temporary_.c_str(), "wb");
  if (!stream_) throw std::runtime_error(temporary_.string() + ": cannot write");
}

AtomicFile::~AtomicFile() {
  if (stream_) std::fclose(stream_);
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::write(std::string_view text) {
  if (finished_) throw std::logic_error(temporary_.string() + ": written after it was finished");
  failed_ = failed_ || std::fwrite(text.data(), 1, text.size(), stream_) != text.size();
}

void AtomicFile::finish(bool sync) {
  if (finished_) return;
  finished_ = true;
  const bool ok = !failed_ && std::fflush(stream_) == 0 && (!sync || ::fsync(::fileno(stream_)) == 0);
  const bool closed = std::fclose(stream_) == 0;
  stream_ = nullptr;
  if (!ok || !closed) throw std::runtime_error(temporary_.string() + ": write failed");
}

void AtomicFile::commit() {
  if (!finished_) throw std::logic_error(temporary_.string() + ": committed before it was finished");
  std::filesystem::rename(temporary_, file_);
  committed_ = true;
}

void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync) {
  AtomicFile out(file);
  out.write(content);
  out.finish(sync);
  out.commit();
}

}  // namespace heptaplan
