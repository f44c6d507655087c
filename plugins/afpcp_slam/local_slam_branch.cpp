// Issue 21: two hypotheses through a doubtful match. Without odometry a wrong scan match is
// only visible in its scores (match_quality.h), and local SLAM may never recover from it (the
// scans after it are matched against submaps that now hold it). So after a doubtful match with
// a runner-up pose, local SLAM is also run on from that pose for options.branch_frames frames;
// the runner-up is taken when its matches of those frames score higher on average by more
// than the doubt margin (doubt_min_margin), else the first match is kept. Both share every
// finished submap (the states are immutable values), so a branch costs one more scan match per
// frame while it is open.
#include <memory>

#include "local_slam.h"

namespace agrimap::afpcp {
namespace {

double score_of(const LocalSlamUpdate& up) { return up.matched ? up.match.score : 0.0; }

// A mutable copy of `update`'s state with `branch` (and the counters) in it.
LocalSlamUpdate with_branch(LocalSlamUpdate update, std::shared_ptr<const LocalSlamBranch> branch,
                            int followed, int taken) {
  auto st = std::make_shared<LocalSlamState>(*update.state);
  st->branch = std::move(branch);
  st->branches_followed = followed;
  st->branches_taken = taken;
  update.state = std::move(st);
  return update;
}

}  // namespace

LocalSlamUpdate add_scan(const std::shared_ptr<const LocalSlamState>& previous,
                         const LaserScan& scan, const OdometryTrack& odometry,
                         const LocalSlamOptions& o) {
  if (o.branch_frames <= 0) return add_single_scan(previous, scan, odometry, o);
  LocalSlamOptions single = o;
  single.branch_frames = 0;
  const int followed = previous ? previous->branches_followed : 0;
  const int taken = previous ? previous->branches_taken : 0;
  const LocalSlamBranch* open = previous ? previous->branch.get() : nullptr;
  if (!open) {
    std::optional<LocalSlamUpdate> runner_up;
    LocalSlamUpdate up = add_single_scan(previous, scan, odometry, single, &runner_up);
    if (!runner_up) return with_branch(std::move(up), nullptr, followed, taken);
    auto branch = std::make_shared<LocalSlamBranch>();
    branch->frame = static_cast<int>(up.state->frames.size()) - 1;
    branch->left = o.branch_frames;
    branch->state = with_branch(std::move(*runner_up), nullptr, 0, 0).state;
    up.branch = BranchEvent::kStarted;
    return with_branch(std::move(up), std::move(branch), followed + 1, taken);
  }
  // Both hypotheses take this frame.
  LocalSlamUpdate kept = add_single_scan(previous, scan, odometry, single);
  LocalSlamUpdate other = add_single_scan(open->state, scan, odometry, single);
  auto next = std::make_shared<LocalSlamBranch>(*open);
  next->kept_score += score_of(kept);
  next->other_score += score_of(other);
  ++next->compared;
  if (--next->left > 0) {
    next->state = other.state;
    return with_branch(std::move(kept), std::move(next), followed, taken);
  }
  next->state = nullptr;
  // The runner-up must win clearly: by more than the doubt margin per frame on average (the
  // same mean-score scale), or a near tie in a corridor would swap a right match for a wrong
  // one.
  if (next->other_score - next->kept_score > o.doubt.min_margin * next->compared) {
    other.branch = BranchEvent::kTookRunnerUp;
    other.decided = *next;
    return with_branch(std::move(other), nullptr, followed, taken + 1);
  }
  kept.branch = BranchEvent::kKeptFirst;
  kept.decided = *next;
  return with_branch(std::move(kept), nullptr, followed, taken);
}

}  // namespace agrimap::afpcp
