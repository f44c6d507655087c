// The one declaration of every parameter of the maize_loam pipeline, bound to the option
// structs the stages read; each step receives its own member of Config.
#pragma once

#include <memory>

#include "ground_filter.h"
#include "pipeline/param_table.h"
#include "stalks.h"
#include "tracker.h"

namespace agrimap::maize {

// The exported plant map.
struct ExportOptions {
  double sensor_height = 1.2;     // [m] LiDAR above the base origin
  double grid_resolution = 0.05;  // [m/cell] stalk occupancy grid
  int min_hits = 2;               // map registrations a stalk needs to be exported
};

struct Config {
  GroundOptions ground;      // Sec. 2.3
  StalkOptions stalks;       // Sec. 2.4, 2.5.1
  OdometryOptions odometry;  // Sec. 2.5.2
  MappingOptions mapping;    // Sec. 2.6
  ExportOptions exports;
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();

}  // namespace agrimap::maize
