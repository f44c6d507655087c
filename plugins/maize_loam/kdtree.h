// A 3D kd-tree over a fixed point set (nanoflann, kept out of this header): radius and
// nearest-neighbour queries for DBSCAN, region growing and association.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace agrimap::maize {

class KdTree {
 public:
  explicit KdTree(std::vector<Eigen::Vector3f> points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  // Indices of the points within `radius` [m] of q, ascending.
  void radius(const Eigen::Vector3f& q, float radius, std::vector<int>* out) const;
  const std::vector<Eigen::Vector3f>& points() const;
  std::size_t size() const { return points().size(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agrimap::maize
