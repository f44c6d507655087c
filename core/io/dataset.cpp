#include "io/dataset.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/cloud_dataset.h"
#include "io/las_dataset.h"
#include "io/laser_log_dataset.h"
#include "io/rosbag_dataset.h"
#include "pipeline/hash.h"

namespace agrimap::io {
namespace {

// Frames follow the first input's stream; each further input gets its latest message at or
// before the frame's stamp.
class DatasetFrameSource : public pipeline::FrameSource {
 public:
  struct Binding {
    std::string input, stream;
    std::size_t count;
  };
  DatasetFrameSource(std::shared_ptr<Dataset> ds, std::vector<Binding> b)
      : ds_(std::move(ds)), bindings_(std::move(b)) {}
  std::size_t size() const override { return bindings_.front().count; }
  double stamp(std::size_t i) const override { return ds_->stamp(bindings_.front().stream, i); }
  std::uint64_t key(std::size_t i) const override {
    pipeline::Hasher h;
    h.add(ds_->content_key()).add(bindings_.front().stream).add(static_cast<std::uint64_t>(i));
    return h.digest();
  }
  Expected<pipeline::ProductMap> load(std::size_t i, pipeline::Context& ctx) override {
    pipeline::ProductMap out;
    for (std::size_t b = 0; b < bindings_.size(); ++b) {
      const auto& bind = bindings_[b];
      std::size_t index = i;
      if (b > 0) {
        const double t = stamp(i);
        std::size_t n = 0;
        while (n < bind.count && ds_->stamp(bind.stream, n) <= t) ++n;
        if (n == 0) continue;
        index = n - 1;
      }
      auto p = ds_->read(bind.stream, index, ctx);
      if (!p.ok()) return Error{p.error()};
      out[bind.input] = *p;
    }
    return out;
  }

 private:
  std::shared_ptr<Dataset> ds_;
  std::vector<Binding> bindings_;
};

}  // namespace

Expected<std::shared_ptr<Dataset>> open_dataset(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pcd" || ext == ".ply" || ext == ".bin") return CloudFileDataset::open(path);
  // Content first: a ROS 1 bag starts with its version line whatever the file is called.
  char magic[13] = {};
  std::ifstream(path, std::ios::binary).read(magic, 12);
  if (std::string(magic) == "#ROSBAG V2.0" || ext == ".bag") return RosBagDataset::open(path);
  if (std::string(magic, 4) == "LASF" || ext == ".las" || ext == ".laz") {
    return LasDataset::open(path);
  }
  if (ext == ".log" || ext == ".gz" || ext == ".dat") return LaserLogDataset::open(path);
  return Error{path + ": unsupported file type '" + ext + "'"};
}

Expected<std::shared_ptr<pipeline::FrameSource>> make_frame_source(
    std::shared_ptr<Dataset> dataset, const pipeline::PipelineDef& pipeline,
    const std::map<std::string, std::string>& choices) {
  if (pipeline.inputs.empty()) {
    return Error{"pipeline '" + pipeline.id + "' declares no inputs"};
  }
  const auto streams = dataset->streams();
  std::vector<DatasetFrameSource::Binding> bindings;
  for (const auto& in : pipeline.inputs) {
    const StreamInfo* found = nullptr;
    if (auto it = choices.find(in.name); it != choices.end()) {
      for (const auto& s : streams) found = s.name == it->second ? &s : found;
      if (!found) {
        return Error{dataset->path() + ": input '" + in.name + "' is bound to stream '" +
                     it->second + "', which the file does not have"};
      }
      if (found->type != in.type) {
        return Error{dataset->path() + ": stream '" + found->name + "' is " + found->type +
                     ", input '" + in.name + "' needs " + in.type};
      }
    } else {
      for (const auto& s : streams) {
        if (!found && s.type == in.type && s.readable) found = &s;
      }
    }
    if (!found) {
      if (in.optional) continue;
      return Error{dataset->path() + ": no " + in.type + " stream for input '" + in.name + "'"};
    }
    bindings.push_back({in.name, found->name, found->count});
  }
  if (bindings.empty() || bindings.front().input != pipeline.inputs.front().name) {
    return Error{dataset->path() + ": no stream for the primary input '" +
                 pipeline.inputs.front().name + "'"};
  }
  return std::shared_ptr<pipeline::FrameSource>(
      std::make_shared<DatasetFrameSource>(std::move(dataset), std::move(bindings)));
}

}  // namespace agrimap::io
