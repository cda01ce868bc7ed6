// libFuzzer target: the scene loader (parse_scene) on arbitrary bytes. `make fuzz` runs it.
#include "targets.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heptaplan::fuzz::scene_input({reinterpret_cast<const char*>(data), size});
  return 0;
}
