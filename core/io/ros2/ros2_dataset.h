// ROS 2 recordings as Datasets: rosbag2's sqlite3 storage (a folder with metadata.yaml and
// .db3 files) and MCAP files. Both list the same streams as the ROS 1 reader (topic name,
// agrimap type "LaserScan", "PointCloud2", "Odometry", "Imu", "NavSatFix", "TF"; other topics
// listed with their ROS 2 type and readable = false) and decode CDR messages into the same
// products. Opening reads the message index only (sqlite: ids and stamps; MCAP: the summary
// and message indexes, or a linear scan of the records when the summary is missing); read()
// fetches and decodes one message. Stamps are receive (log) times [s].
//
// No Debian 12 package reads ROS 2 bags (no rosbag2, no mcap library), so these readers are
// our own, on top of libsqlite3, libzstd and liblz4 (whose headers stay in the .cpp files).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "model/transform_tree.h"

namespace agrimap::io {

class Ros2Dataset : public Dataset {
 public:
  std::vector<StreamInfo> streams() const override;
  double stamp(const std::string& stream, std::size_t index) const override;
  // A TF stream (tf2_msgs/msg/TFMessage) returns the whole TransformTree, as the ROS 1 reader.
  Expected<pipeline::Product> read(const std::string& stream, std::size_t index,
                                   pipeline::Context& ctx) override;
  // Every TFMessage topic merged, "/tf_static" (or any topic ending in _static) as static
  // edges; the same tree the ROS 1 reader builds. A full pass with progress and
  // cancellation; cached. Corrupt messages are skipped with a warning.
  Expected<std::shared_ptr<const TransformTree>> transform_tree(pipeline::Context& ctx);
  // The serialized message (CDR with its 4-byte encapsulation header), for pass-through.
  Expected<std::string> raw(const std::string& stream, std::size_t index);
  // The ROS 2 type of a topic, e.g. "sensor_msgs/msg/LaserScan"; "" when absent.
  std::string ros_type(const std::string& topic) const;

 protected:
  // One message in the index: receive time and two storage-specific locators.
  struct Entry {
    std::uint64_t stamp_ns = 0;
    std::uint64_t a = 0, b = 0;
  };
  struct Topic {
    StreamInfo info;
    std::string ros_type;  // ROS 2 spelling
    std::string encoding;  // "cdr" when decodable
    std::vector<Entry> entries;
  };
  explicit Ros2Dataset(std::string path) : Dataset(std::move(path)) {}
  // Index in topics_ of the topic with this name, added when new (valid until finish_index).
  std::size_t topic(const std::string& name, const std::string& ros_type,
                    const std::string& encoding);
  // Sorts entries by stamp and fills the StreamInfo of every topic; call at the end of open.
  void finish_index();
  // The bytes of one message; called with mutex_ held.
  virtual Expected<std::string> fetch(const Topic& topic, const Entry& entry) = 0;

  std::vector<Topic> topics_;

 private:
  const Topic* find(const std::string& name) const;
  std::mutex mutex_;       // fetch() touches file handles and caches
  std::mutex tree_mutex_;  // one transform_tree() pass at a time
  std::shared_ptr<const TransformTree> tree_;
};

// rosbag2 sqlite3 storage. `path` is the bag folder, its metadata.yaml, or one .db3 file.
// A folder whose metadata.yaml names mcap storage opens as McapDataset. Compressed rosbag2
// bags (compression_format zstd) are refused with a message.
Expected<std::shared_ptr<Dataset>> open_rosbag2(const std::string& path);
// An MCAP file (magic "\x89MCAP0\r\n"), chunked or not, chunks uncompressed, zstd or lz4.
Expected<std::shared_ptr<Dataset>> open_mcap(const std::string& path);

}  // namespace agrimap::io
