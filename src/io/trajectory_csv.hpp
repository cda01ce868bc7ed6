// trajectory.csv's text in pieces, for writing it without holding it whole (private to io).
#pragma once

#include "heptaplan/trajectory.hpp"
#include "io/text_sink.hpp"

namespace heptaplan {

// The text of trajectory_csv(trajectory, rows), handed to `sink` in order in pieces of whole
// rows, each about 64 kB.
void trajectory_csv_pieces(const Trajectory& trajectory, int rows, const TextSink& sink);

}  // namespace heptaplan
