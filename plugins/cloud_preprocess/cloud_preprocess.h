// The cloud-preprocessing pipeline: crop -> voxel -> outliers, on any point cloud agrimap
// opens. Its parameter table is the single declaration of its parameters.
#pragma once

#include <memory>

#include "pipeline/pipeline.h"

namespace agrimap::preprocess {

struct Config {
  bool crop_enabled;         // apply the ROI
  Roi roi;                   // [m] box and horizontal range, in the cloud's frame
  double voxel_size;         // [m] voxel edge; 0 disables downsampling
  bool outliers_enabled;     // apply statistical outlier removal
  int outlier_neighbours;    // k nearest neighbours for the mean distance
  double outlier_std_ratio;  // threshold in standard deviations of the mean distance
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();
std::shared_ptr<const pipeline::PipelineDef> make_pipeline();

}  // namespace agrimap::preprocess
