#include "pipeline/frame_source.h"

#include "pipeline/hash.h"

namespace agrimap::pipeline {

MemoryFrameSource::MemoryFrameSource(std::vector<Frame> frames, std::uint64_t salt)
    : frames_(std::move(frames)), salt_(salt) {}

std::uint64_t MemoryFrameSource::key(std::size_t i) const {
  Hasher h;
  h.add("memory-frame").add(salt_).add(static_cast<std::uint64_t>(i));
  return h.digest();
}

Expected<ProductMap> MemoryFrameSource::load(std::size_t i, Context&) {
  if (i >= frames_.size()) return Error{"frame " + std::to_string(i) + " out of range"};
  return frames_[i].products;
}

}  // namespace agrimap::pipeline
