// Runs one pipeline on one frame source: step by step, to a time, or to the end, with a step
// cache so that a parameter change re-runs only the steps that read it and those after them.
// Control calls (pause, cancel) are thread-safe; the others belong to one worker thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/context.h"
#include "pipeline/frame_source.h"
#include "pipeline/pipeline.h"
#include "pipeline/step_cache.h"

namespace agrimap::pipeline {

enum class RunState { kIdle, kPaused, kCancelled, kDone, kFailed };
const char* state_name(RunState s);

struct RunOutcome {
  RunState state = RunState::kIdle;
  std::string error;  // for kFailed: names the step and frame
};

struct StepStats {
  std::string id;
  std::size_t executions = 0;  // real runs since the session started
  std::size_t cache_hits = 0;
  double last_ms = 0.0;       // [ms] of the last real run
  double total_ms = 0.0;      // [ms] over all real runs
  bool last_was_hit = false;  // the most recent call came from the cache
};

struct SessionOptions {
  std::size_t cache_budget_bytes = std::size_t{2} << 30;
  // Whether per-frame step outputs go into the cache. A session that revisits frames (the
  // GUI: scrubbing, a parameter change re-running the frames) keeps this on. A one-pass batch
  // run (agrimap-cli run) never reads them back: off, it holds only the latest frame's
  // products instead of every frame's clouds (batch step outputs are still cached).
  bool cache_frames = true;
};

class Session {
 public:
  Session(std::shared_ptr<const PipelineDef> pipeline, std::shared_ptr<FrameSource> source,
          SessionOptions options = {});

  const PipelineDef& pipeline() const { return *pipeline_; }
  const FrameSource& source() const { return *source_; }
  const ParamValues& params() const { return values_; }

  // Validates and applies; on any issue nothing changes. A value equal to the current one
  // invalidates nothing. A real change moves the cursor back to the first frame (cached
  // results of unaffected steps are reused) and remembers where the session was for rerun().
  std::vector<Issue> set_param(const std::string& key, const ParamValue& value);
  std::vector<Issue> set_params(const ParamValues& values);
  // A product the project supplies rather than the frames: an operator's corrections that a
  // step reads as an input (e.g. "pose_graph_edits"). Every step reading `name` sees it and
  // its key enters theirs; a product under another key invalidates like a parameter change
  // (rerun() brings the results back up to date), an empty one removes the input.
  void set_input(const std::string& name, Product product);

  RunOutcome step();                     // one frame, or one batch step after the frames
  RunOutcome run();                      // to the end, or until paused/cancelled
  RunOutcome run_to(double stamp);       // frames with stamp <= `stamp` [s]
  RunOutcome run_frames(std::size_t n);  // until n frames are done
  RunOutcome rerun();                    // back to where the last parameter change found it
  void pause() { pause_.store(true); }   // stops after the current frame
  void cancel() { ctx_.cancel(); }       // stops within the current frame
  void reset();                          // cursor to the start; the cache is kept

  std::size_t frames_done() const { return next_frame_; }
  std::size_t batch_steps_done() const { return batch_done_; }
  bool finished() const;
  // Latest product of every name (the frame inputs and every step output so far).
  const ProductMap& products() const { return latest_; }
  const std::vector<StepStats>& stats() const { return stats_; }
  Context& context() { return ctx_; }
  const StepCache& cache() const { return cache_; }

 private:
  RunOutcome advance();  // one unit of work
  RunOutcome run_frame();
  RunOutcome run_batch_step();
  // Runs (or fetches) step `index` on `available`; adds its outputs there.
  RunOutcome execute(std::size_t index, ProductMap& available);
  std::uint64_t step_key(std::size_t index, const ProductMap& available) const;
  RunOutcome finish_stop(RunState s);

  std::shared_ptr<const PipelineDef> pipeline_;
  std::shared_ptr<FrameSource> source_;
  ParamValues values_;
  std::shared_ptr<const void> config_;
  std::vector<std::vector<std::string>> reads_;  // per step: parameter keys it reads
  std::size_t first_batch_ = 0;                  // index of the first batch step
  Context ctx_;
  StepCache cache_;
  bool cache_frames_ = true;
  std::atomic<bool> pause_{false};

  std::size_t next_frame_ = 0;
  std::size_t batch_done_ = 0;
  std::size_t resume_frames_ = 0, resume_batch_ = 0;
  ProductMap latest_;
  ProductMap side_;                       // set_input()'s products
  std::vector<ProductMap> prev_outputs_;  // per step: outputs at the previous frame
  std::vector<std::uint64_t> prev_keys_;  // per step: key at the previous frame
  std::vector<StepStats> stats_;
};

}  // namespace agrimap::pipeline
