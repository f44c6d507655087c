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

// A file format a product type is written in: its name (`agrimap-cli run --formats`, a
// project's "formats") and the suffixes of the files it makes ("pgm": .pgm and .yaml).
struct FileFormat {
  std::string name;
  std::vector<std::string> suffixes;
};
// The formats of `product`'s type in the order they are written; empty when it has no writer.
std::vector<FileFormat> export_formats(const pipeline::Product& product);
// Every type's format names, once each: pcd, ply, las, bag, pgm, tif, tum, csv, geojson.
const std::vector<std::string>& export_format_names();

// Writes `product` into `dir` and returns every path written, the main file first; an error
// names the product when its type has no writer. `provenance` goes into the files that can
// hold it (GeoTIFF metadata, YAML and TUM comments, GeoJSON properties). `formats`: the names
// of the formats to write (empty: all of the type's); a name the type lacks is an error
// naming the type's formats, and nothing is written.
Expected<std::vector<std::string>> export_product_files(
    const pipeline::Product& product, const std::string& name, const std::string& dir,
    const ExportProvenance& provenance = {}, const std::vector<std::string>& formats = {});

// The first (main) file of export_product_files(), for callers that record one path.
Expected<std::string> export_product(const pipeline::Product& product, const std::string& name,
                                     const std::string& dir);

}  // namespace agrimap::io
