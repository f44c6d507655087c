#include "run/pipeline_fit.h"

#include <algorithm>

namespace agrimap::run {
namespace {

bool has_stream(const std::vector<io::StreamInfo>& streams, const std::string& type,
                std::size_t min_count = 1) {
  return std::any_of(streams.begin(), streams.end(), [&](const io::StreamInfo& s) {
    return s.readable && s.type == type && s.count >= min_count;
  });
}

}  // namespace

PipelineFit pipeline_fit(const pipeline::PipelineDef& def, const io::Dataset& dataset) {
  if (def.inputs.empty())
    return {false, "a simulator: it makes its own recording (File > Simulate)"};
  const auto streams = dataset.streams();
  for (const auto& in : def.inputs) {
    if (in.optional || has_stream(streams, in.type)) continue;
    const bool vowel = std::string("AEIOU").find(in.type.front()) != std::string::npos;
    return {false, std::string(vowel ? "needs an " : "needs a ") + in.type +
                       " stream for its input '" + in.name + "'; " + dataset.path() + " has none"};
  }
  return {true, ""};
}

std::string best_pipeline(const std::vector<std::shared_ptr<const pipeline::PipelineDef>>& defs,
                          const io::Dataset& dataset) {
  const auto streams = dataset.streams();
  auto runnable = [&](const std::string& id) {
    return std::any_of(defs.begin(), defs.end(), [&](const auto& d) {
      return d->id == id && pipeline_fit(*d, dataset).runnable;
    });
  };
  std::vector<std::string> wanted;
  if (has_stream(streams, "LaserScan")) wanted.push_back("cartographer2d_scan");
  if (has_stream(streams, "PointCloud2", 2) && has_stream(streams, "Odometry")) {
    wanted.push_back("afpcp");
  }
  if (has_stream(streams, "PointCloud2") && !has_stream(streams, "PointCloud2", 2)) {
    wanted.push_back("cloud_preprocess");
  }
  for (const auto& id : wanted) {
    if (runnable(id)) return id;
  }
  for (const auto& d : defs) {
    if (pipeline_fit(*d, dataset).runnable) return d->id;
  }
  return "";
}

}  // namespace agrimap::run
