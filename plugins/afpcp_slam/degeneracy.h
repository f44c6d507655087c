// How well a scan constrains translation, after Zhang, Kaess & Singh ("On degeneracy of
// optimization-based state estimation problems", ICRA 2016). In a straight corridor or crop
// row whose ends are out of range every wall normal points across it, so the step along it is
// unobservable from the scan: what local SLAM reports there is the prediction (odometry, or
// constant velocity without it) or whatever the matcher makes of the submap's borders.
//
// The measure is the scan's own geometry, as a point-to-line matcher would see it: the
// information matrix sum(n n^T) of the unit normals of its straight pieces (normals by PCA over
// neighbours in beam order). Normalised by its trace, its smaller eigenvalue is the share of
// the constraint along the weakest direction (0: a perfect corridor, 0.5: a room). Written here
// because PCL's normal estimation works on unordered 3D neighbourhoods (k-d tree), while a
// scan's neighbours are simply the adjacent beams.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace agrimap::afpcp {

struct Degeneracy {
  Eigen::Vector2d weak_direction{1.0, 0.0};  // unit, in the scan (base) frame
  double weak_share = 0.5;  // smaller eigenvalue / trace of the normal information, [0, 0.5]
  int normals = 0;          // points on straight pieces that contributed
};

// `points` in beam order [m]; neighbours within `radius` [m] of a point give its normal.
// Fewer than 10 normals: weak_share 0.5 (no evidence of degeneracy).
Degeneracy scan_degeneracy(const std::vector<Eigen::Vector2d>& points, double radius = 0.3);

// The operator's warning when at least 5 % of the scans have weak_share < 0.02, else
// empty: there the position along the corridor comes from the prediction, not the scans.
std::string degeneracy_warning(const std::vector<double>& weak_shares);

}  // namespace agrimap::afpcp
