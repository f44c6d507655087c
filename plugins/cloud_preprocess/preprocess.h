// Cloud preprocessing: class filter, ROI crop, voxel downsampling and statistical outlier removal
// on agrimap's sensor point type. Plain functions on clouds and frames, no pipeline types, testable
// alone. Steps that drop points subset the frame with subset_points (model/cloud.h), which keeps
// labels, instances, rgb and the source's records in step with the survivors.
#pragma once

#include <pcl/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/expected.h"
#include "model/point_types.h"
#include "model/roi.h"

namespace agrimap::preprocess {

// The options of each stage; their member initialisers are the pipeline's defaults. Every
// stage is off by default, so that a run on defaults keeps the whole cloud (and every LAS
// field of it); a stage that removes points says how many in the Log and the report.
struct ClassFilterOptions {
  // Classes whose points are removed: comma-separated codes and ranges ("7,18", "3-5"); the
  // source's labels (LAS classification, a recording's `label`). Empty keeps every point.
  std::string drop;
};

struct CropOptions {
  bool enabled = false;  // apply the ROI
  Roi roi;               // [m] box and horizontal range, in the cloud's frame (+-1 km)
};

struct VoxelOptions {
  double size = 0.0;  // [m] voxel edge; 0 disables downsampling
};

struct OutlierOptions {
  bool enabled = false;    // apply statistical outlier removal
  int neighbours = 20;     // k nearest neighbours for the mean distance
  double std_ratio = 2.0;  // threshold in standard deviations of the mean distance
};

// The classes `text` names ("7, 18", "3-5"), ascending without repeats; an error quotes the
// part that is no class code 0-255 or range of them.
Expected<std::vector<std::uint8_t>> parse_classes(const std::string& text);
// Indices of the points whose label is not in `drop` (ascending codes), in input order.
pcl::Indices class_kept(const std::vector<std::uint8_t>& labels,
                        const std::vector<std::uint8_t>& drop);

// Indices of the points inside the box and the horizontal range band of `roi` (points in
// the ROI's frame, [m]), in input order. No single PCL filter combines a box with range limits.
pcl::Indices crop_indices(const Cloud& in, const Roi& roi);
Cloud crop_roi(const Cloud& in, const Roi& roi);

// One centroid per occupied voxel of edge `leaf` [m] (pcl::VoxelGrid). PCL's VoxelGrid
// returns its input unchanged when the cloud's voxel count overflows its int32 index (a
// 1 km aerial tile at 5 cm); such a cloud is split into tiles along voxel boundaries that
// each fit, so the centroids are those of one global grid. Refuses only a single voxel
// column (z) longer than the index holds.
Expected<Cloud> voxel_downsample(const Cloud& in, double leaf);
// The same centroids, each with the mean colour of its voxel's points (per channel, rounded
// down: pcl::VoxelGrid's rule for PointXYZRGB) and the most frequent label (ties: smallest).
// Mean rather than one kept point's colour because the centroid is no input point either:
// it stands for the whole voxel, and a PCD of PointXYZRGB downsampled by PCL matches it.
// Instances are cleared: a centroid merges points of several plants into none of them. Each
// centroid takes the source record (LAS: returns, GPS time, flags ...) of the first input
// point of its voxel, so a voxel of one point keeps all its fields; the georef is kept.
Expected<PointCloudFrame> voxel_downsample(const PointCloudFrame& in, double leaf);

// Indices of the points whose mean distance to their `k` nearest neighbours is within the
// cloud's mean plus `std_ratio` standard deviations (pcl::StatisticalOutlierRemoval).
pcl::Indices outlier_inliers(const Cloud& in, int k, double std_ratio);
Cloud remove_outliers(const Cloud& in, int k, double std_ratio);

}  // namespace agrimap::preprocess
