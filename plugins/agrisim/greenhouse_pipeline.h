// The `agrisim_greenhouse` pipeline: every figure of the scene, sensor and motion as a
// parameter, one batch step that simulates the run, and an exportable recording (bag,
// ground truth TUM, scene JSON).
#pragma once

#include <memory>

#include "pipeline/pipeline.h"

namespace agrimap::agrisim {

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_greenhouse_pipeline();

}  // namespace agrimap::agrisim
