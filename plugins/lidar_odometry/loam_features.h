// A-LOAM's feature extraction (Zhang & Singh, LOAM, RSS 2014, Sec. V-A, eq. 1): per ring,
// the smoothness c of a point from its neighbours along the scan line; in each sector of a
// ring the sharpest points are edges and the smoothest planar points, and picking a point
// excludes its neighbours.
#pragma once

#include <string>

#include "model/cloud.h"
#include "track.h"

namespace agrimap::lidar_odometry {

struct FeatureOptions {
  double range_min = 0.4;          // [m] closer points are dropped (RS-LiDAR-32: 0.4)
  double range_max = 100.0;        // [m]
  int neighbours = 5;              // points each side along the ring for the curvature
  int sectors = 6;                 // per ring, each gets its own quota (A-LOAM: 6)
  int sharp_per_sector = 2;        // edges for scan-to-scan matching
  int less_sharp_per_sector = 20;  // edges for the next sweep and the map
  int flat_per_sector = 4;         // planar points for scan-to-scan matching
  double edge_threshold = 0.1;     // [m^2] curvature above: an edge candidate (A-LOAM: 0.1)
  double plane_threshold = 0.1;    // [m^2] curvature below: a planar candidate
  double less_flat_voxel = 0.2;    // [m] voxel of the less-flat cloud (A-LOAM: 0.2)
  bool remove_ground = true;       // drop points below ground_height (LeGO-LOAM-like)
  double ground_height = 0.15;     // [m] above base_link, through the mounting `sensor`
  SensorOptions sensor;            // the LiDAR mounting
};

// The sweep's features, LiDAR frame.
struct LoamFeatures {
  XyzCloudPtr sharp, less_sharp, flat, less_flat;
  std::size_t points = 0;          // usable input points
  std::size_t in_range = 0;        // finite points in the range band, before the ground cut
  std::size_t ground_removed = 0;  // of those, dropped by the ground cut
  std::string warning;             // why there are none (no ring field, empty sweep), else empty
  bool usable() const { return sharp && flat && !sharp->empty() && !flat->empty(); }
};

// Features of `frame`; a frame without the `ring` field gets none and a warning.
LoamFeatures extract_features(const PointCloudFrame& frame, const FeatureOptions& o);

}  // namespace agrimap::lidar_odometry
