// The cloud-preprocessing pipeline: classes -> crop -> voxel -> outliers, on any point cloud
// agrimap opens. Its parameter table is the single declaration of its parameters; each step reads
// its own stage's options.
#pragma once

#include <memory>

#include "pipeline/pipeline.h"
#include "preprocess.h"

namespace agrimap::preprocess {

struct Config {
  ClassFilterOptions classes;
  CropOptions crop;
  VoxelOptions voxel;
  OutlierOptions outliers;
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();
std::shared_ptr<const pipeline::PipelineDef> make_pipeline();

}  // namespace agrimap::preprocess
