// The `agrisim_orchard` pipeline: a robot drives the lane between two apple or vineyard rows
// with a planar laser at 0.4 m (trunks) or 1.2 m (canopy), as in the phase-correlation
// paper's recordings; writes orchard.bag (/scan, /odom, /tf), ground_truth.tum, scene.json.
#pragma once

#include <memory>

#include "pipeline/pipeline.h"
#include "recording.h"

namespace agrimap::agrisim {

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_orchard_pipeline();

}  // namespace agrimap::agrisim
