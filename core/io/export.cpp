#include "io/export.h"

#include <algorithm>
#include <filesystem>
#include <future>

#include "io/atomic_file.h"
#include "io/cloud/cloud_io.h"
#include "io/geo/geojson.h"
#include "io/grid/geotiff_writer.h"
#include "io/grid/grid_map_io.h"
#include "io/las/las_writer.h"
#include "io/ros1/rosbag_writer.h"
#include "io/trajectory_export.h"
#include "model/cloud.h"
#include "model/lane_graph.h"
#include "model/laser_scan.h"
#include "model/occupancy_grid.h"
#include "model/trajectory.h"

namespace agrimap::io {

namespace {

// The type's formats; `type` names it in errors.
std::vector<FileFormat> formats_of(const pipeline::Product& p, std::string* type = nullptr) {
  const auto named = [&](const char* t, std::vector<FileFormat> f) {
    if (type) *type = t;
    return f;
  };
  if (p.get<PointCloudFrame>()) {
    return named("point cloud", {{"pcd", {".pcd"}}, {"ply", {".ply"}}, {"las", {".las"}}});
  }
  if (p.get<LaserScan>()) return named("laser scan", {{"bag", {".bag"}}});
  if (p.get<OccupancyGrid>()) {
    return named("occupancy grid", {{"pgm", {".pgm", ".yaml"}}, {"tif", {".tif"}}});
  }
  if (p.get<Trajectory>()) {
    return named("trajectory", {{"tum", {".tum"}}, {"csv", {".csv"}}, {"geojson", {".geojson"}}});
  }
  if (p.get<LaneGraph>()) {
    return named("lane graph", {{"geojson", {".geojson"}}, {"csv", {"_nodes.csv", "_edges.csv"}}});
  }
  return {};
}

}  // namespace

std::vector<FileFormat> export_formats(const pipeline::Product& product) {
  return formats_of(product);
}

const std::vector<std::string>& export_format_names() {
  static const std::vector<std::string> names = {"pcd", "ply", "las", "bag",    "pgm",
                                                 "tif", "tum", "csv", "geojson"};
  return names;
}

Expected<std::vector<std::string>> export_product_files(const pipeline::Product& product,
                                                        const std::string& name,
                                                        const std::string& dir,
                                                        const ExportProvenance& provenance,
                                                        const std::vector<std::string>& formats) {
  std::string type;
  const std::vector<FileFormat> own = formats_of(product, &type);
  if (own.empty()) {
    return Error{"product '" + name + "' has no file writer yet (type " + product.type_name() +
                 ")"};
  }
  for (const auto& f : formats) {
    if (std::any_of(own.begin(), own.end(), [&](const FileFormat& o) { return o.name == f; })) {
      continue;
    }
    std::string known;
    for (const auto& o : own) known += (known.empty() ? "" : ", ") + o.name;
    return Error{"product '" + name + "' (" + type + ") has no format '" + f +
                 "' (its formats: " + known + ")"};
  }
  const auto wants = [&](const char* f) {
    return formats.empty() || std::find(formats.begin(), formats.end(), f) != formats.end();
  };
  const std::string base = (std::filesystem::path(dir) / name).string();
  std::vector<std::string> files;
  if (const auto* cloud = product.get<PointCloudFrame>()) {
    // LAS: a cloud read from LAS goes back with its records, CRS, scale/offset and units
    // (write_las_frame); any other cloud as LAS 1.4 format 7 when it has colour (written
    // full-scale 16 bit, k * 257, as the LAS spec asks), else 6, in its georef (a local metre
    // frame without CRS when it has none) and without creation date, so the same cloud gives
    // the same bytes. PCD and PLY hold the float points as they are (metres, local frame).
    // The LAS file is written on a second thread while PCD and PLY (PCL's global state) are
    // written on this one: the writers only read the frame, and on a large cloud the three
    // then take about the longest one's time, not the sum (docs/benchmarks/uav.md).
    const std::string las = base + ".las";
    std::future<Status> las_done;
    if (wants("las")) {
      las_done = std::async(std::launch::async, [&] {
        LasWriteOptions options;
        options.point_format = cloud->has_rgb() ? 7 : 6;
        options.system_id = "agrimap export";
        return write_las_frame(las, *cloud, options);
      });
    }
    Status written;
    for (const char* ext : {"pcd", "ply"}) {  // write_cloud_file picks the format by name
      if (!wants(ext) || !written.ok()) continue;
      files.push_back(base + "." + ext);
      written = write_cloud_file(files.back(), *cloud);
    }
    if (las_done.valid()) {
      const Status s = las_done.get();
      if (written.ok()) written = s;
      files.push_back(las);
    }
    if (!written.ok()) return Error{written.error()};
    return files;
  }
  if (const auto* scan = product.get<LaserScan>()) {  // a one-message ROS 1 bag on /scan
    const std::string path = base + ".bag";
    Ros1BagContent content;
    content.scans["/scan"].push_back(*scan);
    if (auto s = write_ros1_bag(path, content); !s.ok()) return Error{s.error()};
    return std::vector<std::string>{path};
  }
  if (const auto* grid = product.get<OccupancyGrid>()) {
    if (wants("pgm")) {
      auto nav2 = write_nav2_map(*grid, base, provenance);
      if (!nav2.ok()) return Error{"product '" + name + "': " + nav2.error()};
      files = std::move(*nav2);
    }
    if (wants("tif")) {
      files.push_back(base + ".tif");
      if (auto s = write_geotiff(*grid, files.back(), provenance); !s.ok()) {
        return Error{"product '" + name + "': " + s.error()};
      }
    }
    return files;
  }
  if (const auto* trajectory = product.get<Trajectory>()) {
    const std::string tum = base + ".tum", csv = base + ".csv", geojson = base + ".geojson";
    if (wants("tum")) {
      if (auto s = write_tum_with_provenance(*trajectory, tum, provenance); !s.ok()) {
        return Error{"product '" + name + "': " + s.error()};
      }
      files.push_back(tum);
    }
    if (wants("csv")) {
      if (auto s = write_trajectory_csv(*trajectory, csv); !s.ok()) {
        return Error{"product '" + name + "': " + s.error()};
      }
      files.push_back(csv);
    }
    if (wants("geojson")) {
      if (auto s = write_trajectory_geojson(*trajectory, geojson, provenance); !s.ok()) {
        return Error{"product '" + name + "': " + s.error()};
      }
      files.push_back(geojson);
    }
    return files;
  }
  const auto& graph = *product.get<LaneGraph>();  // the last type formats_of() knows
  std::vector<std::pair<std::string, std::string>> texts;
  if (wants("geojson")) {
    texts.emplace_back(base + ".geojson", format_lane_graph_geojson(graph, provenance));
  }
  if (wants("csv")) {
    texts.emplace_back(base + "_nodes.csv", format_lane_nodes_csv(graph));
    texts.emplace_back(base + "_edges.csv", format_lane_edges_csv(graph));
  }
  for (const auto& [path, text] : texts) {
    if (auto s = write_file_atomically(path, text); !s.ok()) {
      return Error{"product '" + name + "': " + s.error()};
    }
    files.push_back(path);
  }
  return files;
}

Expected<std::string> export_product(const pipeline::Product& product, const std::string& name,
                                     const std::string& dir) {
  auto files = export_product_files(product, name, dir);
  if (!files.ok()) return Error{files.error()};
  return files->front();
}

}  // namespace agrimap::io
