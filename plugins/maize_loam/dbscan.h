// DBSCAN (Ester et al. 1996) on a kd-tree: PCL has none. A point with at least `min_points`
// neighbours within `eps` (itself included, as scikit-learn counts) is a core point.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace agrimap::maize {

constexpr int kNoise = -1;

// Cluster label per point (0, 1, ... in discovery order) or kNoise. `neighbours(i, out)` fills
// the ascending indices within eps of point i (itself included); the result depends only on
// those sets, so a brute-force search gives the same labels as the kd-tree.
using NeighbourFn = std::function<void(int, std::vector<int>*)>;
std::vector<int> dbscan(std::size_t n, int min_points, const NeighbourFn& neighbours);

// On a kd-tree over `points`, eps [m].
std::vector<int> dbscan(const std::vector<Eigen::Vector3f>& points, double eps, int min_points);

}  // namespace agrimap::maize
