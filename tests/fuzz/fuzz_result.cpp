// libFuzzer target: the result reader (from_json, for paper case 1) on arbitrary bytes, and
// verify() of every result it accepts against paper case 1. `make fuzz` runs it.
#include "targets.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heptaplan::fuzz::result_input({reinterpret_cast<const char*>(data), size}, heptaplan::fuzz::result_problem());
  return 0;
}
