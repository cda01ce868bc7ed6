// Where a long text goes piece by piece as it is made, so that it is never held whole: each page
// of fresh memory costs a page fault, about 10 us on this project's VM (docs/benchmarks.md).
#pragma once

#include <functional>
#include <string_view>

namespace heptaplan {

using TextSink = std::function<void(std::string_view)>;

}  // namespace heptaplan
