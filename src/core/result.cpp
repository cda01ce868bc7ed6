#include "heptaplan/result.hpp"

namespace heptaplan {

const char* to_string(Status status) {
  switch (status) {
    case Status::success: return "success";
    case Status::no_collision_free_path: return "no_collision_free_path";
    case Status::no_feasible_duration: return "no_feasible_duration";
  }
  return "unknown";
}

}  // namespace heptaplan
