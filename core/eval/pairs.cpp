#include "eval/pairs.h"

#include <algorithm>
#include <cmath>

namespace agrimap::eval {

std::vector<IndexPair> pairs_by_frames(std::size_t count, std::size_t delta, bool all_pairs) {
  std::vector<IndexPair> pairs;
  if (delta == 0) return pairs;
  const std::size_t step = all_pairs ? 1 : delta;
  for (std::size_t i = 0; i + delta < count; i += step) pairs.emplace_back(i, i + delta);
  return pairs;
}

std::vector<IndexPair> pairs_by_path(const Trajectory& t, double delta, double tolerance,
                                     bool all_pairs) {
  std::vector<IndexPair> pairs;
  if (t.empty() || !(delta > 0.0)) return pairs;
  // Accumulated path length at each pose [m].
  std::vector<double> s(t.size(), 0.0);
  for (std::size_t i = 1; i < t.size(); ++i) {
    s[i] = s[i - 1] + (t.poses[i].position() - t.poses[i - 1].position()).norm();
  }
  if (all_pairs) {
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      // s is non-decreasing: the best j is next to the first one with s[j] - s[i] >= delta.
      const auto it =
          std::lower_bound(s.begin() + static_cast<std::ptrdiff_t>(i) + 1, s.end(), s[i] + delta);
      std::size_t best = 0;
      double best_residual = tolerance;
      bool found = false;
      for (auto c : {it - s.begin() - 1, it - s.begin()}) {
        if (c <= static_cast<std::ptrdiff_t>(i) || c >= static_cast<std::ptrdiff_t>(s.size())) {
          continue;
        }
        const double residual = std::abs(s[static_cast<std::size_t>(c)] - s[i] - delta);
        if (residual <= best_residual) {
          best_residual = residual;
          best = static_cast<std::size_t>(c);
          found = true;
        }
      }
      if (found) pairs.emplace_back(i, best);
    }
    return pairs;
  }
  std::vector<std::size_t> ids;
  double path = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) path += (t.poses[i].position() - t.poses[i - 1].position()).norm();
    if (path >= delta) {
      ids.push_back(i);
      path = 0.0;
    }
  }
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.emplace_back(ids[k - 1], ids[k]);
  return pairs;
}

}  // namespace agrimap::eval
