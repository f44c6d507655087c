// The `agrisim_maize` pipeline: the maize field, sensor and motion figures as parameters, one
// batch step that simulates the run, and an exportable recording (labelled bag, ground truth
// TUM, scene JSON).
#pragma once

#include <memory>

#include "pipeline/pipeline.h"

namespace agrimap::agrisim {

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_maize_pipeline();

}  // namespace agrimap::agrisim
