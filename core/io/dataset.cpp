#include "io/dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/cloud/cloud_dataset.h"
#include "io/las/las_dataset.h"
#include "io/laser_logs/laser_log_dataset.h"
#include "io/ros1/rosbag_dataset.h"
#include "io/ros2/ros2_dataset.h"
#include "model/laser_scan.h"
#include "pipeline/hash.h"

namespace agrimap::io {

void Dataset::note_invalid_ranges(pipeline::Context& ctx, const std::string& stream,
                                  std::size_t index, const pipeline::Product& product) {
  const auto* scan = product.get<LaserScan>();
  if (!scan) return;
  std::lock_guard<std::mutex> lock(noted_mutex_);
  if (noted_streams_.count(stream)) return;  // warned once: no per-scan work after that
  const auto nan = std::count_if(scan->ranges.begin(), scan->ranges.end(),
                                 [](float r) { return std::isnan(r); });
  if (nan == 0) return;
  noted_streams_.insert(stream);
  ctx.warn(path() + ": " + stream + " #" + std::to_string(index) + ": " + std::to_string(nan) +
           " of " + std::to_string(scan->ranges.size()) +
           " ranges are NaN (invalid readings, REP 117: the methods skip them); later scans on " +
           "this stream are not reported");
}

namespace {

// Frames follow the first input's stream; each further input gets its latest message at or
// before the frame's stamp.
class DatasetFrameSource : public pipeline::FrameSource {
 public:
  struct Binding {
    std::string input, stream;
    std::size_t count;
    bool windowed = false;
    double before = 0.0, after = 0.0;  // [s]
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
        if (bind.windowed) {
          pipeline::ProductList list;
          // 1 us of slack: stamps are stored as integer nanoseconds, windows as doubles.
          const double lo = t - bind.before - 1e-6, hi = t + bind.after + 1e-6;
          for (std::size_t n = first_at_or_after(bind, lo);
               n < bind.count && ds_->stamp(bind.stream, n) <= hi; ++n) {
            auto p = ds_->read(bind.stream, n, ctx);
            if (!p.ok()) return Error{p.error()};
            list.items.push_back(*p);
          }
          out[bind.input] = pipeline::Product::make(std::move(list), 0);
          continue;
        }
        const std::size_t n = first_at_or_after(bind, std::nextafter(t, 1e300));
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
  // Index of the first message of the binding's stream with stamp >= t (stamps sorted).
  std::size_t first_at_or_after(const Binding& b, double t) const {
    std::size_t lo = 0, hi = b.count;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (ds_->stamp(b.stream, mid) < t) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo;
  }

  std::shared_ptr<Dataset> ds_;
  std::vector<Binding> bindings_;
};

}  // namespace

Expected<std::shared_ptr<Dataset>> open_dataset(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // ROS 2: a rosbag2 folder, its metadata.yaml or a .db3; MCAP by magic or extension.
  if (std::filesystem::is_directory(path, ec) ||
      std::filesystem::path(path).filename() == "metadata.yaml" || ext == ".db3") {
    return open_rosbag2(path);
  }
  if (ext == ".pcd" || ext == ".ply" || ext == ".bin") return CloudFileDataset::open(path);
  // Content first: a ROS 1 bag starts with its version line whatever the file is called.
  char magic[13] = {};
  std::ifstream(path, std::ios::binary).read(magic, 12);
  if (std::string(magic) == "#ROSBAG V2.0" || ext == ".bag") return RosBagDataset::open(path);
  if (std::string(magic, 8) == std::string("\x89MCAP0\r\n", 8) || ext == ".mcap") {
    return open_mcap(path);
  }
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
    bindings.push_back(
        {in.name, found->name, found->count, in.windowed, in.window_before, in.window_after});
  }
  if (bindings.empty() || bindings.front().input != pipeline.inputs.front().name) {
    return Error{dataset->path() + ": no stream for the primary input '" +
                 pipeline.inputs.front().name + "'"};
  }
  return std::shared_ptr<pipeline::FrameSource>(
      std::make_shared<DatasetFrameSource>(std::move(dataset), std::move(bindings)));
}

}  // namespace agrimap::io
