// ROS 1 bags (uncompressed, bz2, lz4) through Debian's rosbag_storage. Opening reads only the
// bag's index (connections and chunk indexes); read() decodes messages on demand, through a
// ReadAhead (io/read_ahead.h) so that a pipeline's frame-by-frame reads of several streams
// decompress each chunk once. rosbag headers stay in the .cpp: this header is light.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "io/read_ahead.h"
#include "model/transform_tree.h"

namespace agrimap::io {

// Every topic is a stream named after it. Types: "LaserScan", "PointCloud2", "Odometry",
// "Imu", "NavSatFix", "TF" (tf2_msgs/TFMessage); other topics are listed with their ROS type
// and readable = false. stamp() and first/last stamps are the bag's receive times.
class RosBagDataset : public Dataset {
 public:
  // Errors name the file (not a bag, truncated index, unsupported version ...).
  static Expected<std::shared_ptr<Dataset>> open(const std::string& path);
  ~RosBagDataset() override;
  std::string format() const override { return "ros1-bag"; }
  std::vector<StreamInfo> streams() const override;
  double stamp(const std::string& stream, std::size_t index) const override;
  // LaserScan, PointCloudFrame, Odometry, Imu, GnssFix products; a TF stream returns the
  // whole TransformTree of /tf and /tf_static (built once, see transform_tree()).
  Expected<pipeline::Product> read(const std::string& stream, std::size_t index,
                                   pipeline::Context& ctx) override;
  // All tf2_msgs/TFMessage topics merged, "/tf_static" (or any topic ending in _static) as
  // static edges. A full pass with progress and cancellation; cached.
  Expected<std::shared_ptr<const TransformTree>> transform_tree(pipeline::Context& ctx);
  // The ROS type of a topic, e.g. "sensor_msgs/LaserScan"; "" when absent.
  std::string ros_type(const std::string& topic) const;

 private:
  struct Impl;
  explicit RosBagDataset(std::string path);
  // Message `index` of topic number `topic` (impl_->topics), with the errors read() returns.
  ReadAhead::Decoded decode(std::size_t topic, std::size_t index) const;
  std::unique_ptr<Impl> impl_;
  std::mutex mutex_;       // rosbag::Bag is not thread-safe
  std::mutex tree_mutex_;  // one transform_tree() pass at a time
  std::shared_ptr<const TransformTree> tree_;
};

// Maps a ROS type to agrimap's stream type ("sensor_msgs/LaserScan" -> "LaserScan"); an
// unknown type maps to itself.
std::string stream_type_for_ros_type(const std::string& ros_type);
// True for "/tf_static" and any topic ending in "_static": its transforms are static edges.
bool is_static_tf_topic(const std::string& topic);

}  // namespace agrimap::io
