// Where a session's frames come from: a dataset's streams mapped onto a pipeline's inputs.
// Batch-only pipelines see one frame holding the whole input.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/context.h"
#include "pipeline/product.h"

namespace agrimap::pipeline {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::size_t size() const = 0;
  virtual double stamp(std::size_t frame) const = 0;  // [s]
  // Identity of the frame's content; equal keys mean equal products.
  virtual std::uint64_t key(std::size_t frame) const = 0;
  // The frame's products, named after the pipeline's inputs.
  virtual Expected<ProductMap> load(std::size_t frame, Context& ctx) = 0;
};

// A fixed list of frames in memory (tests, simulated data, single-file inputs).
class MemoryFrameSource : public FrameSource {
 public:
  struct Frame {
    double stamp = 0.0;
    ProductMap products;
  };
  explicit MemoryFrameSource(std::vector<Frame> frames, std::uint64_t salt = 0);
  std::size_t size() const override { return frames_.size(); }
  double stamp(std::size_t i) const override { return frames_.at(i).stamp; }
  std::uint64_t key(std::size_t i) const override;
  Expected<ProductMap> load(std::size_t i, Context& ctx) override;

 private:
  std::vector<Frame> frames_;
  std::uint64_t salt_;
};

}  // namespace agrimap::pipeline
