// `agrimap-cli sweep`: the grid of settings x recordings, each cell one `agrimap-cli run` of
// the project with `--set` values and `--input` replaced, into DIR/cells/<id>/. The grid is
// written once as DIR/sweep.json, so a restart, `--slurm` and `--collect` see the same cells.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::cli {

// One `--vary key=v1,v2,...`: the values as typed, in their order.
struct Vary {
  std::string key;
  std::vector<std::string> values;
};

// One run of the grid: a recording and one value per varied key.
struct Cell {
  std::string id;     // folder name under DIR/cells/: "<input stem>__key=value__..."
  std::string input;  // absolute path of the recording
  std::map<std::string, std::string> values;  // varied key -> value
};

struct SweepGrid {
  std::string project;  // absolute path of the project file
  std::string expect;   // expectations file (its reference; "{stem}": the recording's), or ""
  std::string best;     // `--best METRIC[:min|max]`, "" for the default
  std::vector<Vary> vary;
  std::vector<std::string> inputs;  // absolute paths
  std::vector<Cell> cells;          // inputs x settings, the first key varying slowest
};

// "key=v1,v2,..." into a Vary; errors quote the flag.
Expected<Vary> parse_vary(const std::string& text);

// The cells of `inputs` x the product of `vary`; ids are unique.
std::vector<Cell> make_cells(const std::vector<std::string>& inputs, const std::vector<Vary>& vary);

// The recordings a `--inputs` glob names (sorted, absolute); an error when it matches none.
Expected<std::vector<std::string>> expand_inputs(const std::string& glob);

// The expectations file of recording `input`: `grid.expect` with "{stem}" replaced by the
// recording's file name without its extension ("" without --expect).
std::string expect_file(const SweepGrid& grid, const std::string& input);

// DIR/cells/<id>.
std::string cell_dir(const std::string& out, const Cell& cell);
// The command of one cell: `<cli> run PROJECT --input X --set k=v ... --out CELL -q`.
std::vector<std::string> cell_argv(const std::string& cli, const SweepGrid& grid,
                                   const std::string& out, const Cell& cell);
// A finished cell: its report.json (written last by `run`) is complete and says "done".
bool cell_done(const std::string& out, const Cell& cell);

nlohmann::json grid_to_json(const SweepGrid& grid);
// DIR/sweep.json back; errors name the file.
Expected<SweepGrid> read_grid(const std::string& out);

}  // namespace agrimap::cli
