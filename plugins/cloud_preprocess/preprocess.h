// Cloud preprocessing: ROI crop, voxel downsampling and statistical outlier removal on
// agrimap's sensor point type. Plain functions on clouds and frames, no pipeline types,
// testable alone. The frame versions keep the per-point vectors of PointCloudFrame (labels,
// instances, rgb) in step with the points that survive.
#pragma once

#include <pcl/types.h>

#include "model/cloud.h"
#include "model/expected.h"
#include "model/point_types.h"
#include "model/roi.h"

namespace agrimap::preprocess {

// The options of each stage; their member initialisers are the pipeline's defaults.
struct CropOptions {
  bool enabled = true;  // apply the ROI
  Roi roi;              // [m] box and horizontal range, in the cloud's frame (default: 1 km)
};
struct VoxelOptions {
  double size = 0.05;  // [m] voxel edge; 0 disables downsampling
};
struct OutlierOptions {
  bool enabled = true;     // apply statistical outlier removal
  int neighbours = 20;     // k nearest neighbours for the mean distance
  double std_ratio = 2.0;  // threshold in standard deviations of the mean distance
};

// Indices of the points inside the box and the horizontal range band of `roi` (points in
// the ROI's frame, [m]), in input order. No single PCL filter combines a box with range limits.
pcl::Indices crop_indices(const Cloud& in, const Roi& roi);
Cloud crop_roi(const Cloud& in, const Roi& roi);

// One centroid per occupied voxel of edge `leaf` [m] (pcl::VoxelGrid). Refuses, instead of
// silently returning the input as PCL does, when the voxel count would overflow its indices.
Expected<Cloud> voxel_downsample(const Cloud& in, double leaf);
// The same centroids, each with the mean colour of its voxel's points (per channel, rounded
// down: pcl::VoxelGrid's rule for PointXYZRGB) and the most frequent label (ties: smallest).
// Mean rather than one kept point's colour because the centroid is no input point either:
// it stands for the whole voxel, and a PCD of PointXYZRGB downsampled by PCL matches it.
// Instances are cleared: a centroid merges points of several plants into none of them.
Expected<PointCloudFrame> voxel_downsample(const PointCloudFrame& in, double leaf);

// Indices of the points whose mean distance to their `k` nearest neighbours is within the
// cloud's mean plus `std_ratio` standard deviations (pcl::StatisticalOutlierRemoval).
pcl::Indices outlier_inliers(const Cloud& in, int k, double std_ratio);
Cloud remove_outliers(const Cloud& in, int k, double std_ratio);

// The frame reduced to the points `kept` (indices into its cloud, in output order), with
// labels, instances and rgb selected alike; a vector that did not match the cloud is cleared.
PointCloudFrame select_points(const PointCloudFrame& in, const pcl::Indices& kept);

}  // namespace agrimap::preprocess
