// heptaplan's core API in one include: describe a Problem, choose Options, plan(), and read
// the Result (its Trajectory answers the state at any time); verify() re-checks a result.
// Files: heptaplan/io/scene.hpp, heptaplan/io/result.hpp; figures: heptaplan/report/report.hpp.
#pragma once

#include "heptaplan/kinematics.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"
#include "heptaplan/trajectory.hpp"
#include "heptaplan/verify.hpp"
