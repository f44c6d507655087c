#include "map_products.h"

#include <cmath>
#include <sstream>

#include "io/las/las_writer.h"
#include "model/atomic_file.h"

namespace agrimap::maize {

namespace {

PointCloudFrame frame_of(Cloud cloud, std::vector<std::uint32_t> inst, double stamp,
                         const std::string& frame) {
  PointCloudFrame f;
  f.stamp = stamp;
  f.frame_id = frame;
  f.fields = {"x", "y", "z"};
  f.cloud = std::make_shared<const Cloud>(std::move(cloud));
  f.instances = std::move(inst);
  return f;
}

void sample(const Line& l, double z0, double z1, std::uint32_t id, Cloud* c,
            std::vector<std::uint32_t>* inst) {
  for (double z = z0; z <= z1; z += 0.02) {
    const Eigen::Vector3d p = l.point + (z - l.point.z()) / l.dir.z() * l.dir;
    c->push_back(at_position(PointXYZIRT{}, p.cast<float>()));
    inst->push_back(id);
  }
}

Eigen::Vector3d foot(const Landmark& l) {
  return l.line.point + (l.z_min - l.line.point.z()) / l.line.dir.z() * l.line.dir;
}

class PlantMap : public pipeline::Exportable {
 public:
  PlantMap(std::vector<Landmark> stalks, PointCloudFrame cloud)
      : stalks_(std::move(stalks)), cloud_(std::move(cloud)) {}
  Expected<std::vector<std::string>> write(const std::string& dir,
                                           pipeline::Context&) const override {
    std::ostringstream s;
    s.precision(10);
    s << "{\"type\": \"FeatureCollection\", \"name\": \"maize stalks\", \"features\": [";
    for (std::size_t i = 0; i < stalks_.size(); ++i) {
      const Eigen::Vector3d p = foot(stalks_[i]);
      s << (i ? ",\n" : "\n") << "{\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", "
        << "\"coordinates\": [" << p.x() << ", " << p.y() << ", " << p.z() << "]}, "
        << "\"properties\": {\"id\": " << i + 1 << ", \"hits\": " << stalks_[i].hits
        << ", \"height\": " << stalks_[i].z_max - stalks_[i].z_min << "}}";
    }
    s << "\n]}\n";
    const std::string geo = dir + "/stalks.geojson", las = dir + "/map_cloud.las";
    if (auto st = write_file_atomically(geo, s.str()); !st.ok()) return Error{st.error()};
    if (!cloud_.cloud->empty()) {
      if (auto st = io::write_las_frame(las, cloud_); !st.ok()) return Error{st.error()};
    }
    return std::vector<std::string>{"stalks.geojson", "map_cloud.las"};
  }
  std::size_t bytes() const override {
    return sizeof(*this) + stalks_.size() * sizeof(Landmark) + product_bytes(cloud_);
  }

 private:
  std::vector<Landmark> stalks_;
  PointCloudFrame cloud_;
};

}  // namespace

PointCloudFrame line_samples(const std::vector<StalkFeature>& stalks, double stamp,
                             const std::string& frame) {
  Cloud c;
  std::vector<std::uint32_t> inst;
  for (const auto& s : stalks) {
    double z0 = 1e9, z1 = -1e9;
    for (const auto& p : s.points) {
      z0 = std::min(z0, p.z());
      z1 = std::max(z1, p.z());
    }
    sample(s.line, z0, z1, static_cast<std::uint32_t>(std::max(0, s.id)), &c, &inst);
  }
  return frame_of(std::move(c), std::move(inst), stamp, frame);
}

PointCloudFrame map_cloud(const MapState& map, double stamp) {
  Cloud c;
  for (const auto& chunk : map.chunks) c += *chunk;
  return frame_of(std::move(c), {}, stamp, "map");
}

PointCloudFrame landmark_samples(const MapState& map, int min_hits, double stamp) {
  Cloud c;
  std::vector<std::uint32_t> inst;
  for (std::size_t k = 0; k < map.landmarks.size(); ++k) {
    const auto& l = map.landmarks[k];
    if (l.hits >= min_hits)
      sample(l.line, l.z_min, l.z_max, static_cast<std::uint32_t>(k + 1), &c, &inst);
  }
  return frame_of(std::move(c), std::move(inst), stamp, "map");
}

OccupancyGrid stalk_grid(const MapState& map, int min_hits, double resolution, double stamp) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  std::vector<Eigen::Vector3d> feet;
  for (const auto& l : map.landmarks) {
    if (l.hits < min_hits) continue;
    feet.push_back(foot(l));
    x0 = std::min(x0, feet.back().x());
    y0 = std::min(y0, feet.back().y());
    x1 = std::max(x1, feet.back().x());
    y1 = std::max(y1, feet.back().y());
  }
  // No confirmed stalk: a grid over the path, every cell free of stalks (the map step warns).
  for (std::size_t k = 0; feet.empty() && k < map.poses.size(); ++k) {
    const Eigen::Vector3d p = map.poses[k].second.translation();
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  if (x0 > x1) return OccupancyGrid{};
  GridGeometry g;
  g.resolution = resolution;
  g.origin = Pose2{x0 - 1.0, y0 - 1.0, 0.0};
  g.width = static_cast<int>(std::ceil((x1 - x0 + 2.0) / resolution));
  g.height = static_cast<int>(std::ceil((y1 - y0 + 2.0) / resolution));
  OccupancyGrid grid = OccupancyGrid::make(g, 0);
  grid.stamp = stamp;
  for (const auto& p : feet) {
    const int cx = static_cast<int>(std::floor((p.x() - g.origin.x) / resolution));
    const int cy = static_cast<int>(std::floor((p.y() - g.origin.y) / resolution));
    if (g.contains(cx, cy)) grid.at(cx, cy) = 100;
  }
  return grid;
}

pipeline::ExportablePtr plant_map(const MapState& map, int min_hits) {
  std::vector<Landmark> stalks;
  for (const auto& l : map.landmarks) {
    if (l.hits >= min_hits) stalks.push_back(l);
  }
  return std::make_shared<PlantMap>(std::move(stalks), map_cloud(map, 0.0));
}

}  // namespace agrimap::maize
