#include "refine.h"

#include <cmath>

#include "correlative_matcher.h"
#include "geometry2d.h"
#include "probability_grid.h"

namespace agrimap::phasecorr {

namespace {

// The local map: the last scans of the track, each at least `spacing` from the one drawn after it.
afpcp::ProbabilityGrid local_map(const TrackPtr& last, const RefinementOptions& o, int* scans) {
  afpcp::ProbabilityGrid grid(o.resolution);
  const TrackNode* drawn = nullptr;
  *scans = 0;
  for (const TrackNode* n = last.get(); n && *scans < o.window; n = n->previous.get()) {
    if (!n->points || n->points->empty()) continue;
    if (drawn && afpcp::distance(drawn->pose, n->pose) < o.spacing) continue;
    afpcp::RangeData data;
    data.returns = *n->points;
    grid.insert(data, n->pose, o.hit_probability, o.miss_probability);
    drawn = n;
    ++*scans;
  }
  return grid;
}

}  // namespace

Refined refine_pose(const TrackPtr& last, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& initial, const RefinementOptions& o) {
  Refined r;
  r.pose = initial;
  if (o.mode == Refinement::kNone || !last || points.size() < 3) return r;
  const afpcp::ProbabilityGrid grid = local_map(last, o, &r.scans);
  if (grid.empty() || r.scans == 0) return r;
  Pose2 start = initial;
  if (o.mode == Refinement::kCorrelativeCeres) {
    const afpcp::MatchResult c = afpcp::match_correlative(grid, points, initial, o.correlative);
    if (c.converged) start = c.pose;
  }
  const afpcp::MatchResult m = afpcp::match_ceres(grid, points, initial, start, o.ceres);
  // Ceres stopping at max_iterations still lowered the cost: its pose is used.
  if (!std::isfinite(m.pose.x) || !std::isfinite(m.pose.y) || !std::isfinite(m.pose.yaw)) return r;
  r.pose = m.pose;
  r.refined = true;
  r.score = afpcp::match_score(grid, points, m.pose);
  return r;
}

}  // namespace agrimap::phasecorr
