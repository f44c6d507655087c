#include "dbscan.h"

#include <deque>

#include "kdtree.h"

namespace agrimap::maize {

std::vector<int> dbscan(std::size_t n, int min_points, const NeighbourFn& neighbours) {
  constexpr int kUnvisited = -2;
  std::vector<int> label(n, kUnvisited);
  std::vector<int> nb, nb2;
  int cluster = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (label[i] != kUnvisited) continue;
    neighbours(static_cast<int>(i), &nb);
    if (static_cast<int>(nb.size()) < min_points) {
      label[i] = kNoise;
      continue;
    }
    label[i] = cluster;
    std::deque<int> queue(nb.begin(), nb.end());
    while (!queue.empty()) {
      const int j = queue.front();
      queue.pop_front();
      if (label[j] == kNoise) label[j] = cluster;  // a border point
      if (label[j] != kUnvisited) continue;
      label[j] = cluster;
      neighbours(j, &nb2);
      if (static_cast<int>(nb2.size()) >= min_points)
        queue.insert(queue.end(), nb2.begin(), nb2.end());
    }
    ++cluster;
  }
  return label;
}

std::vector<int> dbscan(const std::vector<Eigen::Vector3f>& points, double eps, int min_points) {
  KdTree tree(points);
  const float r = static_cast<float>(eps);
  return dbscan(points.size(), min_points,
                [&](int i, std::vector<int>* out) { tree.radius(points[i], r, out); });
}

}  // namespace agrimap::maize
