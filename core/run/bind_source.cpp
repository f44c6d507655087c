#include "run/bind_source.h"

namespace agrimap::run {

Expected<std::shared_ptr<pipeline::FrameSource>> bind_source(
    const pipeline::PipelineDef& def, std::shared_ptr<io::Dataset> dataset,
    const std::map<std::string, std::string>& streams) {
  if (def.inputs.empty()) {
    return std::shared_ptr<pipeline::FrameSource>(std::make_shared<pipeline::MemoryFrameSource>(
        std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  }
  if (!dataset) return Error{"pipeline '" + def.id + "' needs an input file"};
  return io::make_frame_source(std::move(dataset), def, streams);
}

}  // namespace agrimap::run
