// A pipeline: its inputs, parameters and ordered steps. Plugins build one with
// PipelineBuilder<Config>; the engine sees only this type-erased definition.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/param.h"
#include "pipeline/param_table.h"
#include "pipeline/step.h"

namespace agrimap::pipeline {

// A stream the pipeline consumes, e.g. {"cloud", "PointCloud2"}; the session's frame source
// provides it under `name` in every frame. Filled by name:
// `InputSpec::stream("odom", "Odometry").optional().windowed(0.1, 0.25).describe("...")`.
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

  static InputSpec stream(std::string name, std::string type) {
    InputSpec in;
    in.name = std::move(name);
    in.type = std::move(type);
    return in;
  }
  InputSpec& may_be_absent(bool yes = true) {
    optional = yes;
    return *this;
  }
  InputSpec& window(double before, double after) {
    windowed = true;
    window_before = before;
    window_after = after;
    return *this;
  }
  InputSpec& describe(std::string text) {
    help = std::move(text);
    return *this;
  }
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
  // Where each parameter's bound members lie inside the plugin's Config; with the steps'
  // slices this says which steps read it (`affects` is derived from it; tests check it).
  std::map<std::string, std::vector<MemberRange>> param_members;
  // Mistakes in the plugin's parameter declarations (ParamTable::declaration_errors); the
  // registry refuses a pipeline that has any.
  std::vector<std::string> declaration_errors;

  const ParamSpec* find_param(const std::string& key) const;
  const StepDef* find_step(const std::string& id) const;
  ParamValues defaults() const;
  // Type, range and cross-field checks of complete values.
  std::vector<Issue> validate(const ParamValues& values) const;
  // Parses `key=value` overrides onto `values`; unknown and unused keys are errors.
  std::vector<Issue> apply_overrides(const std::vector<std::string>& assignments,
                                     ParamValues& values) const;
};

// Typed construction. A step receives one slice of Config (a member, reached by a chain of
// member pointers) or none; the parameters bound inside its slice are the ones it reads, so
// `ParamSpec::affects` is derived here, never typed.
template <class Config>
class PipelineBuilder {
 public:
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
  // `fn(const Slice&, StepIO&, Context&)` where Slice is the member at `path`; with no path
  // the slice is the whole Config (a pipeline of one step, or a step that reads everything).
  template <class Fn, class... Path>
  PipelineBuilder& step(StepDef s, Fn fn, Path... path) {
    MemberRange r{0, sizeof(Config)};
    if constexpr (sizeof...(Path) > 0) r = member_range<Config>(path...);
    s.slice_offset = r.offset;
    s.slice_size = r.size;
    s.run = [fn = std::move(fn), path...](const void* c, StepIO& io, Context& ctx) -> Status {
      return fn(follow(*static_cast<const Config*>(c), path...), io, ctx);
    };
    def_.steps.push_back(std::move(s));
    return *this;
  }
  // A step that reads no parameter: `fn(StepIO&, Context&)`.
  template <class Fn>
  PipelineBuilder& step_without_params(StepDef s, Fn fn) {
    s.run = [fn = std::move(fn)](const void*, StepIO& io, Context& ctx) -> Status {
      return fn(io, ctx);
    };
    def_.steps.push_back(std::move(s));
    return *this;
  }

  std::shared_ptr<const PipelineDef> build() const {
    auto def = std::make_shared<PipelineDef>(def_);
    const auto specs = table_->specs();
    const auto ranges = table_->member_ranges();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      ParamSpec spec = specs[i];
      spec.affects.clear();
      for (const auto& step : def->steps) {
        const MemberRange slice{step.slice_offset, step.slice_size};
        bool reads = false;
        for (const auto& r : ranges[i]) reads = reads || (slice.size > 0 && r.inside(slice));
        if (reads) spec.affects.push_back(step.id);
      }
      if (spec.affects.empty()) continue;
      def->param_members[spec.key] = ranges[i];
      def->params.push_back(std::move(spec));
    }
    def->declaration_errors = table_->declaration_errors();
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
