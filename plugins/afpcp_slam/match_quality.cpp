#include "match_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace agrimap::afpcp {

MatchQuality measure_match_quality(const PrecomputedGrids& grids, const ScoreField& scores,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& pose,
                                   const Pose2& predicted, const BranchAndBoundOptions& window,
                                   double conflict_share) {
  MatchQuality q;
  q.measured = true;
  q.score = field_score(scores, points, pose);
  q.conflict_share = conflict_share;
  const Exclusion around{{pose}};
  const MatchResult other = match_branch_and_bound(grids, points, predicted, window, &around);
  q.runner_up = other.converged ? field_score(scores, points, other.pose) : 0.0;
  q.has_runner_up = other.converged;
  if (other.converged) q.runner_up_pose = other.pose;
  q.margin = q.score - q.runner_up;
  return q;
}

bool is_doubtful(const MatchQuality& q, const DoubtOptions& o) {
  return q.measured && (q.margin < o.min_margin || q.conflict_share > o.max_conflict_share);
}

std::vector<DoubtfulStretch> doubtful_stretches(const std::vector<MatchQuality>& nodes,
                                                const DoubtOptions& o) {
  std::vector<DoubtfulStretch> out;
  bool open = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const MatchQuality& q = nodes[i];
    if (!is_doubtful(q, o)) {
      open = false;
      continue;
    }
    const int k = static_cast<int>(i);
    if (!open) out.push_back({k, k, q.margin, q.conflict_share});
    open = true;
    DoubtfulStretch& s = out.back();
    s.last = k;
    s.min_margin = std::min(s.min_margin, q.margin);
    s.max_conflict_share = std::max(s.max_conflict_share, q.conflict_share);
  }
  return out;
}

std::string describe(const DoubtfulStretch& s, const std::vector<double>& stamps) {
  auto stamp = [&](int k) {
    return k >= 0 && static_cast<std::size_t>(k) < stamps.size() ? stamps[k] : NAN;
  };
  char b[200];
  std::snprintf(b, sizeof b,
                "doubtful trajectory: nodes %d-%d (t %.1f-%.1f s), margin to the next-best pose "
                "%.3f, %.0f %% of the beams through walls",
                s.first, s.last, stamp(s.first), stamp(s.last), s.min_margin,
                100.0 * s.max_conflict_share);
  return b;
}

}  // namespace agrimap::afpcp
