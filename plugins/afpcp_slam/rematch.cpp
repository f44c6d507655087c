#include "rematch.h"

#include <algorithm>
#include <cmath>

#include "fast_correlative_matcher.h"
#include "free_space.h"
#include "geometry2d.h"
#include "match_quality.h"
#include "score_field.h"

namespace agrimap::afpcp {
namespace {

constexpr double kHit = 0.55, kMiss = 0.49;  // local SLAM's submap update
constexpr double kUnknownScore = 0.3;        // as the scan-only presets' likelihood_unknown
constexpr double kConflictMargin = 0.15;     // [m] 3 cells, as local SLAM's check

}  // namespace

int rematch_doubtful_nodes(const LocalSlamState& state, const GlobalSlamOptions& o,
                           PoseGraphResult& graph) {
  const int n = static_cast<int>(std::min(state.nodes.size(), graph.node_poses.size()));
  std::vector<bool> doubtful(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) doubtful[k] = is_doubtful(state.nodes[k].quality, o.doubt);
  int changed = 0;
  for (int k = 0; k < n; ++k) {
    const Node& node = state.nodes[static_cast<std::size_t>(k)];
    if (!doubtful[k] || !node.match_points || node.match_points->empty()) continue;
    // The neighbours' scans that are not doubtful themselves, at their optimised poses.
    ProbabilityGrid grid;
    int used = 0;
    for (int j = std::max(0, k - o.rematch_neighbours);
         j <= std::min(n - 1, k + o.rematch_neighbours); ++j) {
      if (j == k || doubtful[j]) continue;
      grid.insert(*state.nodes[static_cast<std::size_t>(j)].range_data, graph.node_poses[j], kHit,
                  kMiss);
      ++used;
    }
    if (used < 2) continue;
    const auto& pts = *node.match_points;
    const Pose2 current = graph.node_poses[static_cast<std::size_t>(k)];
    const BranchAndBoundOptions& w = o.rematch_window;
    const int cells = static_cast<int>(std::ceil(w.linear_window / grid.resolution()));
    const int depth =
        std::clamp(1 + static_cast<int>(std::ceil(std::log2(std::max(1, cells)))), 1, 8);
    const ScoreField field = ScoreField::likelihood(grid, o.rematch_sigma, kUnknownScore);
    const PrecomputedGrids grids(field, depth, search_region(field, pts, current, w, depth));
    const MatchResult coarse = match_branch_and_bound(grids, pts, current, w);
    if (!coarse.converged) continue;
    const MatchResult fine = match_ceres(field, pts, coarse.pose, coarse.pose, o.refine);
    const double share =
        beam_conflict_share(grid, node.range_data->returns, fine.pose, kConflictMargin);
    const MatchQuality q = measure_match_quality(grids, field, pts, fine.pose, current, w, share);
    if (is_doubtful(q, o.doubt) || q.score <= field_score(field, pts, current)) continue;
    graph.node_poses[static_cast<std::size_t>(k)] = fine.pose;
    for (auto& c : graph.constraints) {
      if (c.node == k && !c.loop) {
        c.relative =
            compose(inverse(graph.submap_poses[static_cast<std::size_t>(c.submap)]), fine.pose);
      }
    }
    ++changed;
  }
  return changed;
}

}  // namespace agrimap::afpcp
