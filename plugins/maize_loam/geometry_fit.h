// Robust fits shared by the ground filter and the stalk lines: least-squares and RANSAC planes
// and lines (Fischler and Bolles), on Eigen points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ground_filter.h"
#include "model/point_types.h"

namespace agrimap::maize {

using Points = std::vector<Eigen::Vector3d>;

// Least-squares plane (smallest principal axis), normal up; false for < 3 points.
bool fit_plane_lsq(const Points& pts, Plane* plane);

// RANSAC plane: most inliers within `threshold` [m] among planes whose normal is within
// `max_tilt` [rad] of vertical, refined by least squares on its inliers.
bool fit_plane_ransac(const Points& pts, double threshold, int iterations, double max_tilt,
                      std::uint64_t seed, Plane* plane);

// A 3D line: a point and a unit direction (z >= 0).
struct Line {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d dir = Eigen::Vector3d::UnitZ();
  // Distance [m] of p from the line.
  double distance(const Eigen::Vector3d& p) const { return (p - point).cross(dir).norm(); }
};

// RANSAC line: most inliers within `threshold` [m] among lines within `max_tilt` [rad] of
// vertical (stalks stand up), refined by the inliers' principal axis; `inliers` gets their
// indices. False for < 2 points or no line within the tilt.
bool fit_line_ransac(const Points& pts, double threshold, int iterations, double max_tilt,
                     std::uint64_t seed, Line* line, std::vector<int>* inliers);

// `p` (intensity, ring, time kept) moved to position q [m].
inline PointXYZIRT at_position(PointXYZIRT p, const Eigen::Vector3f& q) {
  p.x = q.x();
  p.y = q.y();
  p.z = q.z();
  return p;
}

// Quartiles Q1, Q3 of `v` (copied), linear interpolation.
void quartiles(std::vector<double> v, double* q1, double* q3);

}  // namespace agrimap::maize
