// The files `agrimap-cli run` writes for a SLAM run: trajectory.tum (agrimap::write_tum),
// map.pgm + map.yaml (Nav2 map_server layout, trinary) and report.json. Kept in the plugin
// until core/io exports Trajectory and OccupancyGrid products itself.
#pragma once

#include <string>

#include "model/occupancy_grid.h"
#include "model/trajectory.h"
#include "pipeline/exportable.h"

namespace agrimap::afpcp {

// Nav2 map_server PGM: 0 occupied (>= 65 %), 254 free (<= 19.6 %), 205 unknown or between;
// the first row of the image is the grid's top (largest y).
std::string format_pgm(const OccupancyGrid& grid);
// Nav2 map YAML naming `image`, with the grid's resolution and origin [m, rad].
std::string format_map_yaml(const OccupancyGrid& grid, const std::string& image);

// Exportable bundle of one run's trajectory, map and summary (`report_json`, a JSON text).
class SlamExport : public pipeline::Exportable {
 public:
  SlamExport(Trajectory trajectory, OccupancyGrid map, std::string report_json)
      : trajectory_(std::move(trajectory)), map_(std::move(map)), report_(std::move(report_json)) {}
  Expected<std::vector<std::string>> write(const std::string& dir,
                                           pipeline::Context& ctx) const override;
  std::size_t bytes() const override;

 private:
  Trajectory trajectory_;
  OccupancyGrid map_;
  std::string report_;
};

}  // namespace agrimap::afpcp
