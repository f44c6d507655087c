// Which pose pairs a relative error compares: a fixed number of frames apart, or a travelled
// path length apart, with evo's "consecutive pairs" or "all pairs" semantics
// (evo.core.filters: filter_pairs_by_index, filter_pairs_by_path).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "model/trajectory.h"

namespace agrimap::eval {

using IndexPair = std::pair<std::size_t, std::size_t>;  // (i, j), i < j

// Frames: consecutive pairs (0, d), (d, 2d), ...; all pairs (i, i + d) for every i.
std::vector<IndexPair> pairs_by_frames(std::size_t count, std::size_t delta, bool all_pairs);

// Path length [m] along `t`'s positions.
// Consecutive pairs (evo semantics): walking from pose 0, the path is summed pose to pose and
// an index is kept (and the sum reset) whenever the sum reaches delta; consecutive kept indices
// form the pairs. As in evo, the first kept index is the first pose at least delta from the
// start, not pose 0. All pairs: for each i, the j > i whose path length from i is nearest to
// delta, kept when within `tolerance` [m] of it.
std::vector<IndexPair> pairs_by_path(const Trajectory& t, double delta, double tolerance,
                                     bool all_pairs);

}  // namespace agrimap::eval
