#include "model/pose_graph_2d.h"

#include <cmath>

namespace agrimap {
namespace {

template <class T>
int find_stamp(const std::vector<T>& items, double stamp) {
  int best = -1;
  double best_d = kPoseStampTolerance;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double d = std::abs(items[i].stamp - stamp);
    if (d <= best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

}  // namespace

int PoseGraph2D::find_node(double stamp) const { return find_stamp(nodes, stamp); }
int PoseGraph2D::find_submap(double stamp) const { return find_stamp(submaps, stamp); }

std::size_t product_bytes(const PoseGraph2D& g) {
  std::size_t b = sizeof(g) + g.submaps.size() * sizeof(PoseGraph2D::Submap) +
                  g.links.size() * sizeof(PoseGraph2D::Link);
  for (const auto& n : g.nodes) b += sizeof(n) + n.submaps.size() * sizeof(int);
  return b;
}

}  // namespace agrimap
