// Time-varying frame tree from /tf and /tf_static: each child frame has one parent and a
// sorted list of stamped T_parent_child. Lookups chain edges through the common ancestor and
// interpolate each edge in time (linear translation, slerp rotation). Units: [s], [m].
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap {

// Pose of `child` in `parent` at `stamp`: p_parent = T_parent_child * p_child.
struct StampedTransform {
  double stamp = 0.0;  // [s]
  std::string parent;
  std::string child;
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
};

class TransformTree {
 public:
  // Adds one sample; static transforms hold at every time. Re-parenting a frame is an error.
  Status add(const StampedTransform& transform, bool is_static);
  // T_target_source at `stamp`: maps points in `source` into `target`. Dynamic edges are
  // interpolated between their samples; a stamp outside an edge's samples by more than
  // `tolerance` [s] is an error naming the edge, within it the nearest sample is used.
  Expected<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source,
                                     double stamp, double tolerance = 0.0) const;
  bool has_frame(const std::string& frame) const;
  std::vector<std::string> frames() const;  // every frame named, sorted
  std::size_t sample_count() const;         // transforms stored over all edges
  bool empty() const { return edges_.empty(); }

 private:
  struct Edge {
    std::string parent;
    bool is_static = false;
    std::vector<StampedTransform> samples;  // sorted by stamp
  };
  Expected<Eigen::Isometry3d> edge_at(const std::string& child, const Edge& edge, double stamp,
                                      double tolerance) const;
  std::vector<std::string> chain_to_root(const std::string& frame) const;
  std::map<std::string, Edge> edges_;  // by child frame
};

// Interpolates between two poses: fraction 0 gives `a`, 1 gives `b` (slerp on rotation).
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                              double fraction);

// Approximate memory of a tree [bytes], used by the step cache's budget.
std::size_t product_bytes(const TransformTree& tree);

}  // namespace agrimap
