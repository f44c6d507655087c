// What the session worker reports to the UI thread: the latest products (shared, not
// copied) and the step statistics, taken on the worker thread between steps.
#pragma once

#include <QMetaType>
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/param.h"
#include "pipeline/product.h"
#include "pipeline/session.h"

namespace agrimap::workbench {

struct SessionSnapshot {
  pipeline::ProductMap products;
  std::vector<pipeline::StepStats> stats;
  std::size_t frames_done = 0, frames_total = 0;
  std::size_t batch_done = 0, batch_total = 0;  // batch steps done / declared
  double fraction = 0.0;                        // [0, 1] of the current operation
  std::string what;                             // what the operation is doing now
  bool finished = false;                        // every frame and batch step ran
  // Products a view should show at first: the pipeline's exports, else its last step's
  // outputs (intermediate products start hidden).
  std::vector<std::string> shown;
};

// The end of a command (step, run, reset ...).
struct SessionResult {
  pipeline::RunState state = pipeline::RunState::kIdle;
  std::string error;  // names the step and frame for kFailed
};

// One finished frame: its index, stamp and products (inputs and per-frame step outputs),
// shared with the session's cache.
struct FrameRecord {
  std::size_t index = 0;
  double stamp = 0.0;  // [s]
  pipeline::ProductMap products;
};

// A parameter edit and what validation said about it (empty: applied).
struct ParamResult {
  std::string key;
  std::vector<pipeline::Issue> issues;
  pipeline::ParamValues values;  // the session's values after the edit
};

}  // namespace agrimap::workbench

Q_DECLARE_METATYPE(agrimap::workbench::SessionSnapshot)
Q_DECLARE_METATYPE(agrimap::workbench::SessionResult)
Q_DECLARE_METATYPE(agrimap::workbench::ParamResult)
Q_DECLARE_METATYPE(agrimap::workbench::FrameRecord)
