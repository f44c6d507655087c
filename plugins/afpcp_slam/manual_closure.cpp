#include "manual_closure.h"

#include <cmath>
#include <cstdio>

#include "geometry2d.h"
#include "score_field.h"

namespace agrimap::afpcp {
namespace {

constexpr double kUnknownScore = 0.3;  // as the automatic closures' likelihood field

std::string stamp_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

// The previews' matcher: the run's local SLAM state and global options.
class GraphMatcher : public ConstraintMatcher {
 public:
  GraphMatcher(std::shared_ptr<const LocalSlamState> state, GlobalSlamOptions o)
      : state_(std::move(state)), o_(std::move(o)) {}
  Expected<ConstraintMatch> match(double node, double submap, const Pose2& guess) const override {
    PoseConstraintEdit e;
    e.node_stamp = node;
    e.submap_stamp = submap;
    e.guess = guess;
    auto c = match_manual_closure(*state_, o_, e);
    if (!c.ok()) return Error{c.error()};
    return ConstraintMatch{c->relative, c->score};
  }
  std::vector<Eigen::Vector2d> scan(double node) const override {
    const int j = node_at_stamp(*state_, node);
    if (j < 0) return {};
    const auto& pts = state_->nodes[static_cast<std::size_t>(j)].range_data->returns;
    return {pts.begin(), pts.end()};
  }

 private:
  std::shared_ptr<const LocalSlamState> state_;
  GlobalSlamOptions o_;
};

}  // namespace

int node_at_stamp(const LocalSlamState& state, double stamp) {
  for (std::size_t j = 0; j < state.nodes.size(); ++j) {
    if (std::abs(state.nodes[j].stamp - stamp) <= kPoseStampTolerance) return static_cast<int>(j);
  }
  return -1;
}

double submap_stamp(const LocalSlamState& state, int submap) {
  for (const auto& n : state.nodes) {
    for (int s : n.submaps) {
      if (s == submap) return n.stamp;
    }
  }
  return NAN;
}

int submap_at_stamp(const LocalSlamState& state, double stamp) {
  for (std::size_t s = 0; s < state.submaps.size(); ++s) {
    if (std::abs(submap_stamp(state, static_cast<int>(s)) - stamp) <= kPoseStampTolerance) {
      return static_cast<int>(s);
    }
  }
  return -1;
}

Expected<Constraint> match_manual_closure(const LocalSlamState& state, const GlobalSlamOptions& o,
                                          const PoseConstraintEdit& edit) {
  const int j = node_at_stamp(state, edit.node_stamp);
  const int s = submap_at_stamp(state, edit.submap_stamp);
  if (j < 0) return Error{"no node at " + stamp_text(edit.node_stamp) + " s"};
  if (s < 0) return Error{"no submap starts at " + stamp_text(edit.submap_stamp) + " s"};
  const Node& node = state.nodes[static_cast<std::size_t>(j)];
  const Submap& sm = *state.submaps[static_cast<std::size_t>(s)];
  if (!node.match_points || node.match_points->empty()) {
    return Error{"the node at " + stamp_text(edit.node_stamp) + " s has no scan points"};
  }
  // Branch and bound in the manual window around the guess (no min score), then Ceres, as
  // the automatic closures but always on the submap's likelihood field (local SLAM's sigma):
  // its wide basin forgives a rough placement, where a young submap's probabilities, grey
  // and sparse, let the best mean probability slide along a wall.
  BranchAndBoundOptions window = o.manual_window;
  if (!edit.refine) window.linear_window = window.angular_window = 0.0;
  window.min_score = 0.0;
  const ScoreField field = ScoreField::likelihood(sm.grid, o.rematch_sigma, kUnknownScore);
  const PrecomputedGrids grids(field, o.branch_depth);
  const Pose2 initial = compose(sm.local_pose, edit.guess);
  MatchResult m = match_branch_and_bound(grids, *node.match_points, initial, window);
  if (!m.converged) return Error{"the matcher found no pose near the guess"};
  if (edit.refine) m = match_ceres(field, *node.match_points, m.pose, m.pose, o.refine);
  Constraint c{s, j, compose(inverse(sm.local_pose), m.pose), true, m.score};
  c.manual = true;
  return c;
}

ResolvedEdits resolve_pose_graph_edits(const LocalSlamState& state, const GlobalSlamOptions& o,
                                       const PoseGraphEdits& edits) {
  ResolvedEdits r;
  for (std::size_t i = 0; i < edits.edits.size(); ++i) {
    const auto& e = edits.edits[i];
    const std::string head = (e.kind == PoseConstraintEdit::Kind::kAdd ? "manual loop closure "
                                                                       : "rejected loop closure ") +
                             std::to_string(i + 1) + ": ";
    if (e.kind == PoseConstraintEdit::Kind::kRemove) {
      const int j = node_at_stamp(state, e.node_stamp), s = submap_at_stamp(state, e.submap_stamp);
      if (j < 0 || s < 0) {
        r.problems.push_back(head +
                             (j < 0 ? "no node at " + stamp_text(e.node_stamp)
                                    : "no submap starts at " + stamp_text(e.submap_stamp)) +
                             " s");
      } else {
        r.rejected.emplace(s, j);
      }
      continue;
    }
    auto c = match_manual_closure(state, o, e);
    if (c.ok()) {
      r.manual.push_back(*c);
    } else {
      r.problems.push_back(head + c.error());
    }
  }
  return r;
}

PoseGraph2D graph_view(const std::shared_ptr<const LocalSlamState>& state,
                       const PoseGraphResult& graph, const GlobalSlamOptions& o) {
  PoseGraph2D v;
  for (std::size_t j = 0; j < state->nodes.size() && j < graph.node_poses.size(); ++j) {
    v.nodes.push_back({state->nodes[j].stamp, graph.node_poses[j], state->nodes[j].submaps});
  }
  for (std::size_t s = 0; s < state->submaps.size() && s < graph.submap_poses.size(); ++s) {
    v.submaps.push_back({submap_stamp(*state, static_cast<int>(s)), graph.submap_poses[s]});
  }
  using Link = PoseGraph2D::Link;
  for (const auto& c : graph.constraints) {
    if (!c.loop) continue;
    v.links.push_back({c.node, c.submap, c.score,
                       c.manual ? Link::Origin::kManual : Link::Origin::kAutomatic, false});
  }
  for (const auto& c : graph.rejected) {
    v.links.push_back({c.node, c.submap, c.score, Link::Origin::kAutomatic, true});
  }
  v.edit_problems = graph.edit_problems;
  v.matcher = std::make_shared<GraphMatcher>(state, o);
  return v;
}

}  // namespace agrimap::afpcp
