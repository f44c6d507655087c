// An opened recording with typed streams, read lazily by index. The workbench lists streams;
// sessions read frames through make_frame_source().
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/context.h"
#include "pipeline/frame_source.h"
#include "pipeline/pipeline.h"
#include "pipeline/product.h"

namespace agrimap::io {

struct StreamInfo {
  std::string name;          // topic or stream name, e.g. "/velodyne_points" or "cloud"
  std::string type;          // "PointCloud2", "LaserScan", "Odometry", ... or the ROS type
  std::size_t count = 0;     // messages
  double first_stamp = 0.0;  // [s]
  double last_stamp = 0.0;   // [s]
  bool readable = true;      // false: listed only (no decoder for this type)
};

class Dataset {
 public:
  explicit Dataset(std::string path) : path_(std::move(path)) {}
  virtual ~Dataset() = default;
  const std::string& path() const { return path_; }
  virtual std::string format() const = 0;  // "pcd", "ply", "kitti-bin", ...
  virtual std::vector<StreamInfo> streams() const = 0;
  virtual double stamp(const std::string& stream, std::size_t index) const = 0;  // [s]
  // Message `index` of `stream` decoded into a product (PointCloudFrame for clouds).
  virtual Expected<pipeline::Product> read(const std::string& stream, std::size_t index,
                                           pipeline::Context& ctx) = 0;
  // Stable identity of the file's content, for cache keys and provenance.
  std::uint64_t content_key() const { return content_key_; }

 protected:
  // For a LaserScan product: NaN ranges are invalid readings (REP 117; +inf "no return" and
  // -inf "too close" are valid and not reported). Scanners that give them give them on every
  // scan, so the first scan with any is warned once per stream, the later ones are not.
  void note_invalid_ranges(pipeline::Context& ctx, const std::string& stream, std::size_t index,
                           const pipeline::Product& product);
  std::uint64_t content_key_ = 0;

 private:
  std::string path_;
  std::mutex noted_mutex_;
  std::set<std::string> noted_streams_;  // streams whose invalid ranges were warned about
};

// Opens by content and extension: .pcd .ply (PCL), .bin (KITTI), ROS 1 .bag (by its
// "#ROSBAG V2.0" line or extension), ROS 2 bags (a rosbag2 folder, its metadata.yaml or a
// .db3: sqlite3 storage; MCAP by its magic or .mcap), LAS (LAZ refused), CARMEN
// .log/.log.gz, BreezySLAM .dat. Errors name the file.
Expected<std::shared_ptr<Dataset>> open_dataset(const std::string& path);

// Presents the dataset to a pipeline: each pipeline input is bound to a stream (by `choices`
// input -> stream, else the first stream of the input's type); the first input drives the
// frames. Errors name the input that has no stream.
Expected<std::shared_ptr<pipeline::FrameSource>> make_frame_source(
    std::shared_ptr<Dataset> dataset, const pipeline::PipelineDef& pipeline,
    const std::map<std::string, std::string>& choices = {});

}  // namespace agrimap::io
