// The uav_lanes pipeline: ground (CSF) -> grid -> structure -> topology -> lanes, on one
// photogrammetry or LiDAR cloud. Its parameter table is the one declaration of its
// parameters, bound to the stages' own option structs; each step reads its stage's slice.
#pragma once

#include <memory>

#include "grid_map.h"
#include "ground.h"
#include "lanes.h"
#include "pipeline/pipeline.h"
#include "structure.h"
#include "topology.h"

namespace agrimap::uav {

struct Config {
  GroundOptions ground;
  GridOptions grid;
  StructureOptions structure;
  TopologyOptions topology;
  LaneOptions lanes;
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();
std::shared_ptr<const pipeline::PipelineDef> make_pipeline();

}  // namespace agrimap::uav
