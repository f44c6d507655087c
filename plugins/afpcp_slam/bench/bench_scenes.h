// The four parts of docs/benchmarks/afpcp.md, each a function that runs its scenes and returns
// its Markdown section: (a) crop-row map metrics over the paper's six LADs, (b) localisation
// error at 0.2 / 0.4 / 0.6 m/s, (c) real 2D laser data, (d) speed of `agrimap-cli run`.
#pragma once

#include <string>
#include <vector>

#include "pipeline/param.h"

namespace agrimap::afpcp::bench {

struct BenchOptions {
  std::string work;                 // scratch folder for recordings and runs
  std::string img;                  // where map PNGs go (docs/benchmarks/img)
  std::string img_link;             // the same folder as the document links it (img)
  std::string cli;                  // agrimap-cli executable
  std::string data;                 // the shared data folder (laser2d/, bags/)
  bool quick = false;               // shorter scenes (a smoke run, not for the document)
  std::vector<std::string> logs;    // part (r): CARMEN logs by name ("intel", "fhw", ...)
  pipeline::ParamValues overrides;  // part (r): --set values over each log's preset
};

std::string lad_section(const BenchOptions& o);
std::string speed_section(const BenchOptions& o);
std::string real_data_section(const BenchOptions& o);
std::string timing_section(const BenchOptions& o);

// Part (r), 2D robustness: the table header, and one row per CARMEN log `log` (its preset by
// beam spacing, o.overrides over it; the map drawn into o.img/carmen_<log>.png).
std::string carmen_header();
std::string carmen_row(const BenchOptions& o, const std::string& log);

}  // namespace agrimap::afpcp::bench
