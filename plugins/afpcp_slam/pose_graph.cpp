#include "pose_graph.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>

#include "fast_correlative_matcher.h"
#include "geometry2d.h"
#include "manual_closure.h"
#include "rematch.h"

namespace agrimap::afpcp {
namespace {

constexpr double kLoopUnknownScore = 0.3;  // likelihood in unseen space, as the presets' local

// Sparse pose adjustment residual of one constraint: the error of T_submap^-1 T_node against
// the measured T_submap_node, translation in the submap frame, weighted by sqrt-information.
struct SpaCost {
  Pose2 relative;
  double wt, wr;
  template <typename T>
  bool operator()(const T* const s, const T* const n, T* r) const {
    using std::cos;
    using std::floor;
    using std::sin;
    const T dx = n[0] - s[0], dy = n[1] - s[1];
    const T c = cos(s[2]), si = sin(s[2]);
    r[0] = wt * (c * dx + si * dy - relative.x);
    r[1] = wt * (-si * dx + c * dy - relative.y);
    const T a = n[2] - s[2] - relative.yaw;
    r[2] = wr * (a - 2.0 * M_PI * floor((a + M_PI) / (2.0 * M_PI)));
    return true;
  }
};

std::vector<Constraint> intra_submap_constraints(const LocalSlamState& state) {
  std::vector<Constraint> out;
  for (std::size_t j = 0; j < state.nodes.size(); ++j) {
    for (int s : state.nodes[j].submaps) {
      const Pose2& sp = state.submaps[static_cast<std::size_t>(s)]->local_pose;
      out.push_back({s, static_cast<int>(j), compose(inverse(sp), state.nodes[j].local_pose)});
    }
  }
  return out;
}

// One search round. `poses` gives every node's and submap's current pose in the map frame:
// the local poses in the first round, the optimised ones after. Pairs already constrained by
// an earlier round are not searched again.
void find_loop_closures(const LocalSlamState& state, const GlobalSlamOptions& o,
                        const PoseGraphResult& poses, pipeline::Context& ctx,
                        std::vector<std::unique_ptr<PrecomputedGrids>>& grids,
                        std::vector<std::unique_ptr<ScoreField>>& fields,
                        const std::set<std::pair<int, int>>& rejected, PoseGraphResult& res) {
  const std::size_t n = state.nodes.size();
  const auto stride = static_cast<std::size_t>(std::max(1, o.node_stride));
  std::set<std::pair<int, int>> done;
  for (const auto& c : res.constraints) {
    if (c.loop) done.emplace(c.submap, c.node);
  }
  for (const auto& c : res.rejected) done.emplace(c.submap, c.node);
  for (std::size_t j = 0; j < n; j += stride) {
    if (ctx.cancelled()) return;
    ctx.progress(static_cast<double>(j) / static_cast<double>(n), "loop closure search");
    const Node& node = state.nodes[j];
    if (!node.match_points || node.match_points->empty()) continue;
    for (std::size_t s = 0; s < state.submaps.size(); ++s) {
      const Submap& sm = *state.submaps[s];
      if (!sm.finished) continue;
      if (std::find(node.submaps.begin(), node.submaps.end(), static_cast<int>(s)) !=
          node.submaps.end()) {
        continue;
      }
      const std::pair<int, int> key{static_cast<int>(s), static_cast<int>(j)};
      if (done.count(key) > 0) continue;
      if (distance(poses.node_poses[j], poses.submap_poses[s]) > o.max_distance) continue;
      if (!grids[s]) {
        if (o.loop_likelihood) {
          fields[s] = std::make_unique<ScoreField>(
              ScoreField::likelihood(sm.grid, o.rematch_sigma, kLoopUnknownScore));
          grids[s] = std::make_unique<PrecomputedGrids>(*fields[s], o.branch_depth);
        } else {
          grids[s] = std::make_unique<PrecomputedGrids>(sm.grid, o.branch_depth);
        }
      }
      // Grids live in the local frame: the node's current pose relative to the submap, put
      // at the submap's local pose, is the initial estimate there.
      const Pose2 initial =
          compose(sm.local_pose, compose(inverse(poses.submap_poses[s]), poses.node_poses[j]));
      const MatchResult coarse =
          match_branch_and_bound(*grids[s], *node.match_points, initial, o.search);
      if (!coarse.converged) continue;
      const MatchResult fine =
          fields[s]
              ? match_ceres(*fields[s], *node.match_points, coarse.pose, coarse.pose, o.refine)
              : match_ceres(sm.grid, *node.match_points, coarse.pose, coarse.pose, o.refine);
      if (fine.score < o.search.min_score) continue;
      const Constraint c{static_cast<int>(s), static_cast<int>(j),
                         compose(inverse(sm.local_pose), fine.pose), true, fine.score};
      if (rejected.count(key) > 0) {
        res.rejected.push_back(c);  // found, but the operator took it out
        continue;
      }
      res.constraints.push_back(c);
      ++res.loop_closures;
    }
  }
}

void solve(const GlobalSlamOptions& o, PoseGraphResult& res) {
  std::vector<std::array<double, 3>> s(res.submap_poses.size()), v(res.node_poses.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = {res.submap_poses[i].x, res.submap_poses[i].y, res.submap_poses[i].yaw};
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i] = {res.node_poses[i].x, res.node_poses[i].y, res.node_poses[i].yaw};
  }
  ceres::Problem problem;
  for (const auto& c : res.constraints) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SpaCost, 3, 3, 3>(
                                 new SpaCost{c.relative, o.translation_weight, o.rotation_weight}),
                             c.loop && !c.manual ? new ceres::HuberLoss(o.huber_scale) : nullptr,
                             s[static_cast<std::size_t>(c.submap)].data(),
                             v[static_cast<std::size_t>(c.node)].data());
  }
  if (!s.empty() && problem.HasParameterBlock(s[0].data())) {
    problem.SetParameterBlockConstant(s[0].data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  std::string why;
  if (!options.IsValid(&why)) options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  res.initial_cost = summary.initial_cost;
  res.final_cost = summary.final_cost;
  for (std::size_t i = 0; i < s.size(); ++i) {
    res.submap_poses[i] = {s[i][0], s[i][1], wrap_angle(s[i][2])};
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    res.node_poses[i] = {v[i][0], v[i][1], wrap_angle(v[i][2])};
  }
}

}  // namespace

std::size_t product_bytes(const PoseGraphResult& g) {
  return sizeof(g) + (g.node_poses.size() + g.submap_poses.size()) * sizeof(Pose2) +
         (g.constraints.size() + g.rejected.size()) * sizeof(Constraint);
}

PoseGraphResult optimize_pose_graph(const LocalSlamState& state, const GlobalSlamOptions& o,
                                    pipeline::Context& ctx, const PoseGraphEdits* edits) {
  PoseGraphResult res;
  for (const auto& n : state.nodes) res.node_poses.push_back(n.local_pose);
  for (const auto& s : state.submaps) res.submap_poses.push_back(s->local_pose);
  res.constraints = intra_submap_constraints(state);
  res.converged = true;  // local SLAM's poses satisfy every intra-submap constraint
  std::vector<std::unique_ptr<PrecomputedGrids>> grids(state.submaps.size());
  std::vector<std::unique_ptr<ScoreField>> fields(state.submaps.size());
  // The operator's closures go in first and are optimised before any search, so that the
  // searches start from the corrected poses; the rejected pairs are never added.
  ResolvedEdits resolved;
  if (edits) resolved = resolve_pose_graph_edits(state, o, *edits);
  res.edit_problems = resolved.problems;
  for (const auto& c : resolved.manual) res.constraints.push_back(c);
  res.manual_closures = static_cast<int>(resolved.manual.size());
  if (!resolved.manual.empty()) {
    solve(o, res);
    if (!res.converged) res.warnings.push_back("sparse pose adjustment did not converge");
  }
  // Each round searches from the poses the previous round's optimisation left, so loops
  // that local SLAM's drift had put out of reach come into the window (iterated closest
  // loops; Cartographer gets the same by optimising while it maps).
  for (int round = 0; o.loop_closure && round < std::max(1, o.rounds); ++round) {
    const int before = res.loop_closures;
    const PoseGraphResult poses = res;
    find_loop_closures(state, o, poses, ctx, grids, fields, resolved.rejected, res);
    if (ctx.cancelled()) return res;
    if (res.loop_closures == before) break;
    solve(o, res);
    if (!res.converged) res.warnings.push_back("sparse pose adjustment did not converge");
  }
  if (o.rematch_doubtful && !ctx.cancelled()) {
    res.rematched = rematch_doubtful_nodes(state, o, res);
    if (res.rematched > 0) {
      solve(o, res);
      if (!res.converged) res.warnings.push_back("sparse pose adjustment did not converge");
    }
  }
  ctx.progress(1.0, "pose graph");
  return res;
}

Trajectory assemble_trajectory(const LocalSlamState& state, const PoseGraphResult& graph) {
  Trajectory t;
  t.frame_id = "map";
  t.child_frame_id = "base_link";
  for (const auto& f : state.frames) {
    Pose2 p = f.local_pose;
    if (f.node >= 0 && static_cast<std::size_t>(f.node) < graph.node_poses.size()) {
      const auto k = static_cast<std::size_t>(f.node);
      p = compose(graph.node_poses[k], compose(inverse(state.nodes[k].local_pose), f.local_pose));
    }
    t.poses.push_back({f.stamp, to_isometry(p)});
  }
  return t;
}

OccupancyGrid assemble_map(const LocalSlamState& state, const PoseGraphResult& graph,
                           const MapOptions& options, pipeline::Context& ctx) {
  ProbabilityGrid grid(options.resolution);
  const std::size_t n = std::min(state.nodes.size(), graph.node_poses.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (ctx.cancelled()) break;
    grid.insert(*state.nodes[k].range_data, graph.node_poses[k], options.hit_probability,
                options.miss_probability);
    ctx.progress(static_cast<double>(k + 1) / static_cast<double>(n), "map");
  }
  return grid.to_occupancy_grid("map", state.frames.empty() ? 0.0 : state.frames.back().stamp);
}

}  // namespace agrimap::afpcp
