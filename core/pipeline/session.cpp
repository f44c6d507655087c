#include "pipeline/session.h"

#include <algorithm>
#include <chrono>

#include "pipeline/hash.h"

namespace agrimap::pipeline {

const char* state_name(RunState s) {
  switch (s) {
    case RunState::kIdle:
      return "idle";
    case RunState::kPaused:
      return "paused";
    case RunState::kCancelled:
      return "cancelled";
    case RunState::kDone:
      return "done";
    case RunState::kFailed:
      return "failed";
  }
  return "?";
}

Session::Session(std::shared_ptr<const PipelineDef> pipeline, std::shared_ptr<FrameSource> source,
                 SessionOptions options)
    : pipeline_(std::move(pipeline)),
      source_(std::move(source)),
      values_(pipeline_->defaults()),
      config_(pipeline_->make_config(values_)),
      cache_(options.cache_budget_bytes),
      cache_frames_(options.cache_frames) {
  const auto& steps = pipeline_->steps;
  first_batch_ = steps.size();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].kind == StepKind::kBatch && first_batch_ == steps.size()) first_batch_ = i;
    std::vector<std::string> keys;
    for (const auto& p : pipeline_->params) {
      if (std::find(p.affects.begin(), p.affects.end(), steps[i].id) != p.affects.end()) {
        keys.push_back(p.key);
      }
    }
    reads_.push_back(std::move(keys));
    stats_.push_back(StepStats{steps[i].id});
  }
  prev_outputs_.resize(steps.size());
  prev_keys_.resize(steps.size(), 0);
}

std::vector<Issue> Session::set_param(const std::string& key, const ParamValue& value) {
  ParamValues next = values_;
  next[key] = value;
  return set_params(next);
}

std::vector<Issue> Session::set_params(const ParamValues& values) {
  ParamValues next = values_;
  for (const auto& [k, v] : values) next[k] = v;
  auto issues = pipeline_->validate(next);
  if (!issues.empty()) return issues;
  if (next == values_) return {};
  values_ = std::move(next);
  config_ = pipeline_->make_config(values_);
  resume_frames_ = std::max(resume_frames_, next_frame_);
  resume_batch_ = std::max(resume_batch_, batch_done_);
  reset();
  return {};
}

void Session::set_input(const std::string& name, Product product) {
  auto it = side_.find(name);
  const bool had = it != side_.end();
  if (product.empty() ? !had : had && it->second.key() == product.key()) return;
  if (product.empty()) {
    side_.erase(it);
  } else {
    side_[name] = std::move(product);
  }
  resume_frames_ = std::max(resume_frames_, next_frame_);
  resume_batch_ = std::max(resume_batch_, batch_done_);
  reset();
}

void Session::reset() {
  next_frame_ = 0;
  batch_done_ = 0;
  latest_.clear();
  for (auto& p : prev_outputs_) p.clear();
  std::fill(prev_keys_.begin(), prev_keys_.end(), 0);
}

bool Session::finished() const {
  return next_frame_ >= source_->size() && first_batch_ + batch_done_ >= pipeline_->steps.size();
}

RunOutcome Session::finish_stop(RunState s) {
  if (s == RunState::kCancelled) ctx_.clear_cancel();
  if (s == RunState::kPaused) pause_.store(false);
  return {s, {}};
}

RunOutcome Session::step() {
  pause_.store(false);
  if (finished()) return {RunState::kDone, {}};
  return advance();
}

RunOutcome Session::run() { return run_frames(static_cast<std::size_t>(-1)); }

RunOutcome Session::run_to(double stamp) {
  std::size_t n = next_frame_;
  while (n < source_->size() && source_->stamp(n) <= stamp) ++n;
  return run_frames(n);
}

RunOutcome Session::rerun() {
  const std::size_t frames = resume_frames_, batch = resume_batch_;
  RunOutcome out{RunState::kIdle, {}};
  if (next_frame_ < frames) out = run_frames(frames);
  while (out.state == RunState::kIdle && batch_done_ < batch && !finished()) out = advance();
  if (out.state == RunState::kIdle || out.state == RunState::kDone) {
    resume_frames_ = resume_batch_ = 0;
  }
  return out;
}

RunOutcome Session::run_frames(std::size_t n) {
  pause_.store(false);  // a pause asked for while nothing ran is stale
  const bool to_end = n == static_cast<std::size_t>(-1);
  const std::size_t total = source_->size();
  while (to_end ? !finished() : next_frame_ < std::min(n, total)) {
    if (ctx_.cancelled()) return finish_stop(RunState::kCancelled);
    if (pause_.load()) return finish_stop(RunState::kPaused);
    RunOutcome o = advance();
    if (o.state != RunState::kIdle) return o;
    ctx_.progress(total ? static_cast<double>(next_frame_) / static_cast<double>(total) : 1.0,
                  "frame " + std::to_string(next_frame_) + "/" + std::to_string(total));
  }
  return {finished() ? RunState::kDone : RunState::kIdle, {}};
}

RunOutcome Session::advance() {
  if (next_frame_ < source_->size()) return run_frame();
  return run_batch_step();
}

RunOutcome Session::run_frame() {
  const std::size_t i = next_frame_;
  auto loaded = source_->load(i, ctx_);
  if (!loaded.ok()) {
    return {RunState::kFailed, "frame " + std::to_string(i) + ": " + loaded.error()};
  }
  ProductMap available;
  for (const auto& [name, p] : *loaded) {
    Hasher h;
    h.add("frame").add(source_->key(i)).add(name);
    available[name] = p.rekeyed(h.digest());
  }
  for (const auto& [name, p] : side_) available.emplace(name, p);
  for (std::size_t s = 0; s < first_batch_; ++s) {
    RunOutcome o = execute(s, available);
    if (o.state != RunState::kIdle) return o;
  }
  for (auto& [name, p] : available) latest_[name] = p;
  ++next_frame_;
  return {finished() ? RunState::kDone : RunState::kIdle, {}};
}

RunOutcome Session::run_batch_step() {
  const std::size_t s = first_batch_ + batch_done_;
  if (s >= pipeline_->steps.size()) return {RunState::kDone, {}};
  ProductMap available = latest_;
  for (const auto& [name, p] : side_) available.emplace(name, p);
  RunOutcome o = execute(s, available);
  if (o.state != RunState::kIdle) return o;
  for (const auto& name : pipeline_->steps[s].outputs) {
    if (auto it = available.find(name); it != available.end()) latest_[name] = it->second;
  }
  ++batch_done_;
  return {finished() ? RunState::kDone : RunState::kIdle, {}};
}

std::uint64_t Session::step_key(std::size_t index, const ProductMap& available) const {
  const StepDef& step = pipeline_->steps[index];
  Hasher h;
  h.add("step").add(step.id).add(static_cast<std::uint64_t>(step.version));
  for (const auto& key : reads_[index]) h.add(key).add(canonical(values_.at(key)));
  for (const auto& in : step.inputs) {
    auto it = available.find(in);
    h.add(in).add(it == available.end() ? 0 : it->second.key());
  }
  if (step.kind == StepKind::kPerFrame) {
    h.add(static_cast<std::uint64_t>(next_frame_));
    if (step.stateful) h.add(prev_keys_[index]);
  }
  return h.digest();
}

RunOutcome Session::execute(std::size_t index, ProductMap& available) {
  const StepDef& step = pipeline_->steps[index];
  StepStats& st = stats_[index];
  const std::uint64_t key = step_key(index, available);
  const std::string where =
      "step '" + step.id + "'" +
      (step.kind == StepKind::kPerFrame ? " (frame " + std::to_string(next_frame_) + ")"
                                        : std::string());
  ProductMap outputs;
  const bool cached = cache_frames_ || step.kind != StepKind::kPerFrame;
  if (const ProductMap* hit = cached ? cache_.find(key) : nullptr) {
    outputs = *hit;
    ++st.cache_hits;
    st.last_was_hit = true;
  } else {
    ProductMap inputs;
    for (const auto& in : step.inputs) {
      if (auto it = available.find(in); it != available.end()) inputs[in] = it->second;
    }
    StepIO io(inputs, prev_outputs_[index], next_frame_,
              next_frame_ < source_->size() ? source_->stamp(next_frame_) : 0.0);
    ctx_.set_source(step.id);
    const auto t0 = std::chrono::steady_clock::now();
    Status status;
    try {
      status = step.run(config_.get(), io, ctx_);
    } catch (const std::exception& e) {
      status = Error{e.what()};
    } catch (...) {
      status = Error{"unknown exception"};
    }
    ctx_.set_source("session");
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (ctx_.cancelled()) return finish_stop(RunState::kCancelled);
    if (!status.ok()) return {RunState::kFailed, where + ": " + status.error()};
    for (const auto& name : step.outputs) {
      auto it = io.outputs().find(name);
      if (it == io.outputs().end()) {
        return {RunState::kFailed, where + ": did not produce its output '" + name + "'"};
      }
      Hasher h;
      h.add(key).add(name);
      outputs[name] = it->second.rekeyed(h.digest());
    }
    if (cached) cache_.put(key, outputs);
    ++st.executions;
    st.last_ms = ms;
    st.total_ms += ms;
    st.last_was_hit = false;
  }
  for (const auto& [name, p] : outputs) available[name] = p;
  if (step.kind == StepKind::kPerFrame) {
    prev_outputs_[index] = outputs;
    prev_keys_[index] = key;
  }
  return {RunState::kIdle, {}};
}

}  // namespace agrimap::pipeline
