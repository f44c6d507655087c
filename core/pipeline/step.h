// A step reads named products and parameters and writes named products. Per-frame steps run
// once per sensor frame (SLAM); batch steps run once after the frames (global stages, UAV).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/expected.h"
#include "pipeline/context.h"
#include "pipeline/product.h"

namespace agrimap::pipeline {

enum class StepKind { kPerFrame, kBatch };

// Thrown by StepIO::require when an input is missing; the session reports it as a failure
// of the step, naming the step and the product.
class StepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a step sees while it runs.
class StepIO {
 public:
  StepIO(const ProductMap& inputs, const ProductMap& state, std::size_t frame, double stamp)
      : inputs_(inputs), state_(state), frame_(frame), stamp_(stamp) {}

  template <class T>
  const T* input(const std::string& name) const {
    auto it = inputs_.find(name);
    return it == inputs_.end() ? nullptr : it->second.get<T>();
  }
  template <class T>
  std::shared_ptr<const T> input_shared(const std::string& name) const {
    auto it = inputs_.find(name);
    return it == inputs_.end() ? nullptr : it->second.shared<T>();
  }
  template <class T>
  const T& require(const std::string& name) const {
    const T* p = input<T>(name);
    if (!p) throw StepError("input '" + name + "' is missing or of the wrong type");
    return *p;
  }
  // This step's own output `name` from the previous frame (stateful steps), else nullptr.
  template <class T>
  const T* state(const std::string& name) const {
    auto it = state_.find(name);
    return it == state_.end() ? nullptr : it->second.get<T>();
  }
  template <class T>
  void output(const std::string& name, T value) {
    outputs_[name] = Product::make(std::move(value), 0);
  }
  std::size_t frame() const { return frame_; }
  double stamp() const { return stamp_; }  // [s] of the current frame
  ProductMap& outputs() { return outputs_; }

 private:
  const ProductMap& inputs_;
  const ProductMap& state_;
  ProductMap outputs_;
  std::size_t frame_;
  double stamp_;
};

// Ok, or the failure message (the session names the step and frame).
using StepFn = std::function<Status(const void* config, StepIO& io, Context& ctx)>;

// Filled by name: `StepDef::per_frame("roi", "ROI filter").reads({"cloud"}).writes(...)`.
struct StepDef {
  std::string id;     // unique within the pipeline, snake_case
  std::string label;  // human name
  int version = 1;    // bump when the algorithm's output changes
  StepKind kind = StepKind::kPerFrame;
  std::vector<std::string> inputs;   // product names (frame inputs or earlier outputs)
  std::vector<std::string> outputs;  // product names it writes
  bool stateful = false;             // reads its own previous outputs through StepIO::state
  std::string help;
  StepFn run;
  // Where the step's config slice lies in the plugin's Config (PipelineBuilder::step); the
  // parameters bound inside it are the ones the step reads.
  std::size_t slice_offset = 0, slice_size = 0;

  static StepDef per_frame(std::string id, std::string label) {
    return make(std::move(id), std::move(label), StepKind::kPerFrame);
  }
  static StepDef batch(std::string id, std::string label) {
    return make(std::move(id), std::move(label), StepKind::kBatch);
  }
  StepDef& reads(std::vector<std::string> products) {
    inputs = std::move(products);
    return *this;
  }
  StepDef& writes(std::vector<std::string> products) {
    outputs = std::move(products);
    return *this;
  }
  StepDef& keeps_state() {
    stateful = true;
    return *this;
  }
  StepDef& describe(std::string text) {
    help = std::move(text);
    return *this;
  }
  StepDef& revision(int v) {
    version = v;
    return *this;
  }

 private:
  static StepDef make(std::string id, std::string label, StepKind kind) {
    StepDef s;
    s.id = std::move(id);
    s.label = std::move(label);
    s.kind = kind;
    return s;
  }
};

}  // namespace agrimap::pipeline
