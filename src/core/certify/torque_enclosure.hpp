// Enclosures of the torques of one timed joint path over an interval of r: what the torque
// certificate bisects on. Private to the library (and its tests).
#pragma once

#include "core/math/dual.hpp"
#include "core/math/interval.hpp"
#include "core/model/newton_euler.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/robot.hpp"

#include <span>
#include <vector>

namespace heptaplan {

// Encloses the torques of one path at one duration, gravity included; buffers are allocated
// once.
class TorqueEncloser {
 public:
  using Interval = interval::Interval;

  TorqueEncloser(const Robot& robot, const JointPath& path, double duration);

  // For r in [a, b] and m the midpoint (as rounded): mid[k] encloses tau_k(m), rate[k]
  // dtau_k/dr and value[k] tau_k(r) over all of [a, b]. For a piecewise path [a, b] must lie in
  // one piece (the one that holds a, see JointPath::piece_at): it must not straddle a knot.
  void enclose(double a, double b, std::span<Interval> mid, std::span<Interval> rate, std::span<Interval> value);

 private:
  using DualInterval = dual::Dual<Interval>;

  // The joints' angles and derivatives at m (q_, qd_, qdd_) and over [a, b] (dq_, dqd_, dqdd_).
  void enclose_in_r(double a, double b);
  void enclose_in_piece(double a, double b);

  const Robot& robot_;
  const JointPath& path_;
  std::size_t n_;
  Interval inv_t_, inv_t2_;
  std::vector<Interval> q_, qd_, qdd_;
  std::vector<DualInterval> dq_, dqd_, dqdd_, dtau_;
  std::vector<NewtonEulerLink<Interval>> links_;
  std::vector<NewtonEulerLink<DualInterval>> dual_links_;
  bool in_r_;  // the one piece [0, 1]: u = r, the paper's arithmetic
};

}  // namespace heptaplan
