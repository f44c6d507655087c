// A single point-cloud file (PCD, PLY, KITTI .bin) as a dataset with one stream "cloud".
#pragma once

#include <mutex>

#include "io/dataset.h"
#include "model/cloud.h"

namespace agrimap::io {

class CloudFileDataset : public Dataset {
 public:
  // Checks that the file exists and hashes it; the points are read on first use.
  static Expected<std::shared_ptr<Dataset>> open(const std::string& path);
  std::string format() const override { return format_; }
  std::vector<StreamInfo> streams() const override;
  double stamp(const std::string& stream, std::size_t index) const override;
  Expected<pipeline::Product> read(const std::string& stream, std::size_t index,
                                   pipeline::Context& ctx) override;

 private:
  explicit CloudFileDataset(std::string path) : Dataset(std::move(path)) {}
  std::string format_;
  std::mutex mutex_;
  std::shared_ptr<const PointCloudFrame> cached_;
};

}  // namespace agrimap::io
