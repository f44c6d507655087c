// Which pipelines can run on an opened recording, and which fits it best: what the workbench
// offers and preselects when a file is opened (a method that cannot run is greyed with the
// reason, not offered and then failing).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "pipeline/pipeline.h"

namespace agrimap::run {

struct PipelineFit {
  bool runnable = false;
  std::string reason;  // why not, when !runnable ("needs a LaserScan stream 'scan'")
};

// Every required input of `def` has a stream of its type in `dataset`. A pipeline without
// inputs (a simulator) reads no recording: not runnable on one.
PipelineFit pipeline_fit(const pipeline::PipelineDef& def, const io::Dataset& dataset);

// The id of the pipeline that suits the recording best among the runnable ones: a LaserScan
// stream -> cartographer2d_scan; a single cloud -> cloud_preprocess; a sequence of clouds
// with odometry -> afpcp; else the first runnable in `defs`' order; "" when none runs.
std::string best_pipeline(const std::vector<std::shared_ptr<const pipeline::PipelineDef>>& defs,
                          const io::Dataset& dataset);

}  // namespace agrimap::run
