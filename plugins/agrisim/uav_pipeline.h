// The `agrisim_uav` pipeline: the UAV lane-mapping paper's orchard survey as parameters, one
// batch step, and an exportable product that writes uav.las (LAS 1.4, RGB, classes, CRS),
// poles.csv, labels.tif, lanes.geojson and scene.json.
#pragma once

#include <memory>

#include "pipeline/pipeline.h"

namespace agrimap::agrisim {

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_uav_pipeline();

}  // namespace agrimap::agrisim
