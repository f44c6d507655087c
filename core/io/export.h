// Writes a pipeline product to files chosen by its type. Every file is written atomically
// (temporary file + rename), so a failed export leaves the previous files in place.
//   PointCloudFrame -> <name>.pcd (binary) and <name>.ply
//   LaserScan       -> <name>.bag (a one-message ROS 1 bag on /scan)
//   OccupancyGrid   -> <name>.pgm + <name>.yaml (Nav2 map_server) and <name>.tif (GeoTIFF)
//   Trajectory      -> <name>.tum, <name>.csv and <name>.geojson (the path as a LineString)
//   LaneGraph       -> <name>.geojson (Nav2 route graph), <name>_nodes.csv, <name>_edges.csv
#pragma once

#include <string>
#include <vector>

#include "io/provenance.h"
#include "model/expected.h"
#include "pipeline/product.h"

namespace agrimap::io {

// Writes `product` into `dir` and returns every path written, the main file first; an error
// names the product when its type has no writer. `provenance` goes into the files that can
// hold it (GeoTIFF metadata, YAML and TUM comments, GeoJSON properties).
Expected<std::vector<std::string>> export_product_files(const pipeline::Product& product,
                                                        const std::string& name,
                                                        const std::string& dir,
                                                        const ExportProvenance& provenance = {});

// The first (main) file of export_product_files(), for callers that record one path.
Expected<std::string> export_product(const pipeline::Product& product, const std::string& name,
                                     const std::string& dir);

}  // namespace agrimap::io
