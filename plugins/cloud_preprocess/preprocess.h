// Cloud preprocessing: ROI crop, voxel downsampling and statistical outlier removal on
// agrimap's sensor point type. Plain functions on clouds, no pipeline types, testable alone.
#pragma once

#include "model/expected.h"
#include "model/point_types.h"
#include "model/roi.h"

namespace agrimap::preprocess {

// Keeps the points inside the box and the horizontal range band of `roi` (points in the
// ROI's frame, [m]). No single PCL filter combines a box with range limits.
Cloud crop_roi(const Cloud& in, const Roi& roi);

// One centroid per occupied voxel of edge `leaf` [m] (pcl::VoxelGrid). Refuses, instead of
// silently returning the input as PCL does, when the voxel count would overflow its indices.
Expected<Cloud> voxel_downsample(const Cloud& in, double leaf);

// Drops points whose mean distance to their `k` nearest neighbours exceeds the cloud's mean
// by more than `std_ratio` standard deviations (pcl::StatisticalOutlierRemoval).
Cloud remove_outliers(const Cloud& in, int k, double std_ratio);

}  // namespace agrimap::preprocess
