// `sweep --slurm`: the same grid as a Slurm job array, one array task per cell running the
// cell's own `agrimap-cli run` (a finished cell is skipped, as on one machine).
#pragma once

#include <string>

#include "sweep_grid.h"

namespace agrimap::cli {

// The text of DIR/sweep.slurm; `jobs` > 0 caps the tasks running at once (`--array=0-N%J`).
std::string slurm_script(const std::string& cli, const SweepGrid& grid, const std::string& out,
                         int jobs);

}  // namespace agrimap::cli
