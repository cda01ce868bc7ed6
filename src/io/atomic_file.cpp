#include "io/atomic_file.hpp"

#include <unistd.h>
#include <cstdio>
#include <stdexcept>

namespace heptaplan {

std::filesystem::path write_temporary(const std::filesystem::path& file, const std::string& content, bool sync) {
  std::string name = file.filename().string();
  name.append(".tmp.").append(std::to_string(::getpid()));
  const std::filesystem::path tmp = file.parent_path() / std::string(".").append(name);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                  (!sync || ::fsync(::fileno(f)) == 0);
  if (std::fclose(f) != 0 || !ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(tmp.string() + ": write failed");
  }
  return tmp;
}

void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync) {
  std::filesystem::rename(write_temporary(file, content, sync), file);
}

}  // namespace heptaplan
