// A pipeline: its inputs, parameters and ordered steps. Plugins build one with
// PipelineBuilder<Config>; the engine sees only this type-erased definition.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/param.h"
#include "pipeline/param_table.h"
#include "pipeline/step.h"

namespace agrimap::pipeline {

// A stream the pipeline consumes, e.g. {"cloud", "PointCloud2"}; the session's frame source
// provides it under `name` in every frame.
struct InputSpec {
  std::string name;
  std::string type;  // "PointCloud2", "LaserScan", "Odometry", ...
  bool optional = false;
  std::string help;
  // Secondary inputs only: when true the frame carries a ProductList of every message with
  // stamp in [frame stamp - window_before, frame stamp + window_after] (e.g. the odometry
  // around a LiDAR sweep, for deskewing); otherwise the latest message at or before the
  // frame's stamp.
  bool windowed = false;
  double window_before = 0.0;  // [s]
  double window_after = 0.0;   // [s]
};

struct PipelineDef {
  std::string id;  // globally unique, e.g. "cloud_preprocess"
  std::string label;
  std::string description;
  int version = 1;
  std::string plugin_id;  // filled by the registry
  std::vector<InputSpec> inputs;
  std::vector<StepDef> steps;
  std::vector<ParamSpec> params;     // only the parameters this pipeline's steps read
  std::vector<std::string> exports;  // products `agrimap-cli run` writes at the end
  std::function<std::shared_ptr<const void>(const ParamValues&)> make_config;
  std::function<std::vector<Issue>(const ParamValues&)> cross_check;

  const ParamSpec* find_param(const std::string& key) const;
  const StepDef* find_step(const std::string& id) const;
  ParamValues defaults() const;
  // Type, range and cross-field checks of complete values.
  std::vector<Issue> validate(const ParamValues& values) const;
  // Parses `key=value` overrides onto `values`; unknown and unused keys are errors.
  std::vector<Issue> apply_overrides(const std::vector<std::string>& assignments,
                                     ParamValues& values) const;
};

// Typed construction: steps receive `const Config&`.
template <class Config>
class PipelineBuilder {
 public:
  using TypedFn = std::function<std::string(const Config&, StepIO&, Context&)>;

  PipelineBuilder(std::string id, std::string label, std::shared_ptr<const ParamTable<Config>> t)
      : table_(std::move(t)) {
    def_.id = std::move(id);
    def_.label = std::move(label);
  }
  PipelineBuilder& description(std::string d) {
    def_.description = std::move(d);
    return *this;
  }
  PipelineBuilder& version(int v) {
    def_.version = v;
    return *this;
  }
  PipelineBuilder& input(InputSpec in) {
    def_.inputs.push_back(std::move(in));
    return *this;
  }
  PipelineBuilder& exports(std::vector<std::string> e) {
    def_.exports = std::move(e);
    return *this;
  }
  PipelineBuilder& step(StepDef s, TypedFn fn) {
    s.run = [fn = std::move(fn)](const void* c, StepIO& io, Context& ctx) {
      return fn(*static_cast<const Config*>(c), io, ctx);
    };
    def_.steps.push_back(std::move(s));
    return *this;
  }

  std::shared_ptr<const PipelineDef> build() const {
    auto def = std::make_shared<PipelineDef>(def_);
    for (const auto& spec : table_->specs()) {
      bool used = false;
      for (const auto& a : spec.affects) used = used || def->find_step(a) != nullptr;
      if (used) def->params.push_back(spec);
    }
    auto table = table_;
    def->make_config = [table](const ParamValues& v) -> std::shared_ptr<const void> {
      return std::make_shared<const Config>(table->decode(v));
    };
    def->cross_check = [table](const ParamValues& v) { return table->cross_check(v); };
    return def;
  }

 private:
  std::shared_ptr<const ParamTable<Config>> table_;
  PipelineDef def_;
};

}  // namespace agrimap::pipeline
