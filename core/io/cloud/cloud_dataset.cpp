#include "io/cloud/cloud_dataset.h"

#include <filesystem>

#include "io/cloud/cloud_io.h"
#include "pipeline/hash.h"

namespace agrimap::io {

Expected<std::shared_ptr<Dataset>> CloudFileDataset::open(const std::string& path) {
  auto hash = pipeline::hash_file(path);
  if (!hash.ok()) return Error{hash.error()};
  std::shared_ptr<CloudFileDataset> ds(new CloudFileDataset(path));
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  ds->format_ = ext == ".bin" ? "kitti-bin" : ext.substr(1);
  ds->content_key_ = *hash;
  return std::shared_ptr<Dataset>(ds);
}

std::vector<StreamInfo> CloudFileDataset::streams() const {
  return {StreamInfo{"cloud", "PointCloud2", 1, 0.0, 0.0, true}};
}

double CloudFileDataset::stamp(const std::string&, std::size_t) const { return 0.0; }

Expected<pipeline::Product> CloudFileDataset::read(const std::string& stream, std::size_t index,
                                                   pipeline::Context& ctx) {
  if (stream != "cloud" || index != 0) {
    return Error{path() + ": no message " + std::to_string(index) + " on stream '" + stream + "'"};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!cached_) {
    std::size_t dropped = 0;
    auto frame =
        format_ == "kitti-bin" ? read_kitti_bin(path()) : read_cloud_file(path(), &dropped);
    if (!frame.ok()) return Error{frame.error()};
    if (dropped) ctx.warn(path() + ": dropped " + std::to_string(dropped) + " non-finite points");
    if (frame->cloud->empty()) ctx.warn(path() + ": the cloud is empty");
    cached_ = std::make_shared<const PointCloudFrame>(std::move(*frame));
  }
  return pipeline::Product::make(*cached_, content_key_);
}

}  // namespace agrimap::io
