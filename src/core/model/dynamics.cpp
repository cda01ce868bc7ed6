#include "core/model/dynamics.hpp"

#include "core/model/newton_euler.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace heptaplan {

void inverse_dynamics(const Robot& robot, std::span<const double> q, std::span<const double> qd,
                      std::span<const double> qdd, const Vec2& gravity, std::span<double> tau) {
  const std::size_t n = robot.links.size();
  if (q.size() != n || qd.size() != n || qdd.size() != n || tau.size() != n)
    throw std::invalid_argument("inverse_dynamics: every span needs dof() elements");
  // The planner calls this in its innermost loop: keep the common sizes off the heap.
  constexpr std::size_t stack_links = 64;
  if (n <= stack_links) {
    std::array<NewtonEulerLink<double>, stack_links> links;
    newton_euler<double>(robot, q, qd, qdd, gravity, tau, std::span(links).first(n));
  } else {
    std::vector<NewtonEulerLink<double>> links(n);
    newton_euler<double>(robot, q, qd, qdd, gravity, tau, links);
  }
}

}  // namespace heptaplan
