#include "io/export.h"

#include <filesystem>

#include "io/cloud_io.h"
#include "io/rosbag_writer.h"
#include "model/cloud.h"
#include "model/laser_scan.h"

namespace agrimap::io {

Expected<std::string> export_product(const pipeline::Product& product, const std::string& name,
                                     const std::string& dir) {
  const std::filesystem::path base = std::filesystem::path(dir) / name;
  if (const auto* cloud = product.get<PointCloudFrame>()) {
    const std::string path = base.string() + ".pcd";
    if (auto s = write_cloud_file(path, *cloud); !s.ok()) return Error{s.error()};
    return path;
  }
  if (const auto* scan = product.get<LaserScan>()) {  // a one-message ROS 1 bag on /scan
    const std::string path = base.string() + ".bag";
    Ros1BagContent content;
    content.scans["/scan"].push_back(*scan);
    if (auto s = write_ros1_bag(path, content); !s.ok()) return Error{s.error()};
    return path;
  }
  return Error{"product '" + name + "' has no file writer yet (type " + product.type() + ")"};
}

}  // namespace agrimap::io
