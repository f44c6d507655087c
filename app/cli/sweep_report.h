// What a sweep leaves in DIR once its cells ran (here or on a cluster): sweep.csv, one plot
// per (metric, varied key) in DIR/plots/, and the best setting as DIR/best.agrimap.json.
#pragma once

#include <string>

#include "sweep_grid.h"

namespace agrimap::cli {

// Gathers the cells' results under `out` and writes the files; prints where the best is.
// Exit code: 0 when every cell finished, 1 when some did not (their rows say so) or a file
// could not be written, 2 for a bad --best.
int write_sweep_results(const SweepGrid& grid, const std::string& out, bool quiet);

}  // namespace agrimap::cli
