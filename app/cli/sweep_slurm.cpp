#include "sweep_slurm.h"

#include <filesystem>

namespace agrimap::cli {
namespace {

std::string quoted(const std::string& s) {  // one word for the shell, single quotes
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string slurm_script(const std::string& cli, const SweepGrid& grid, const std::string& out,
                         int jobs) {
  const std::string dir = std::filesystem::absolute(out).string();
  const std::size_t n = grid.cells.size();
  std::string s = "#!/bin/bash\n";
  s += "# agrimap-cli sweep of " + grid.project + ": " + std::to_string(n) +
       " cells, one array task each.\n"
       "# Submit with `sbatch " +
       dir + "/sweep.slurm`, then gather with `agrimap-cli sweep --collect " + dir + "`.\n";
  s += "#SBATCH --job-name=agrimap-sweep\n";
  s += "#SBATCH --array=0-" + std::to_string(n == 0 ? 0 : n - 1) +
       (jobs > 0 ? "%" + std::to_string(jobs) : "") + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --output=" + dir + "/cells/slurm-%A_%a.log\n";
  s += "set -eu\n";
  s += "case \"${SLURM_ARRAY_TASK_ID:?run this with sbatch}\" in\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Cell& c = grid.cells[i];
    std::string cmd;
    for (const auto& a : cell_argv(cli, grid, dir, c)) cmd += (cmd.empty() ? "" : " ") + quoted(a);
    s += "  " + std::to_string(i) + ") cell=" + quoted(c.id) + "; cmd=(" + cmd + ") ;;\n";
  }
  s += "  *) echo \"no cell $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  s += "report=" + quoted(dir + "/cells/") + "\"$cell/report.json\"\n";
  s += "if grep -qs '\"state\": \"done\"' \"$report\"; then\n"
       "  echo \"cell $cell finished earlier\"; exit 0\n"
       "fi\n"
       "mkdir -p \"${report%/*}\"\nrm -f \"$report\"\n"
       "exec \"${cmd[@]}\" > " +
       quoted(dir + "/cells/") + "\"$cell/cell.log\" 2>&1\n";
  return s;
}

}  // namespace agrimap::cli
