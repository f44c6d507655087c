// The Ceres scan matcher: occupied-space cost on a bicubic interpolation of the probability
// grid plus translation and rotation terms (Cartographer's CeresScanMatcher2D formulation,
// written here from the published description).
#include "ceres_matcher.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <cmath>

#include "geometry2d.h"
#include "score_field.h"

namespace agrimap::afpcp {
namespace {

// Score of a cell: the probability grid's matching probability, or a score field's value.
struct ProbabilitySource {
  const ProbabilityGrid& g;
  double at(int cx, int cy) const { return g.probability(cx, cy); }
  double resolution() const { return g.resolution(); }
  const Eigen::Vector2d& origin() const { return g.origin(); }
};
struct FieldSource {
  const ScoreField& f;
  double at(int cx, int cy) const { return f.value(cx, cy); }
  double resolution() const { return f.resolution(); }
  const Eigen::Vector2d& origin() const { return f.origin(); }
};

// Grid of correspondence costs 1 - score for Ceres' interpolator: row = cy, column = cx.
template <typename Source>
class CostGrid {
 public:
  enum { DATA_DIMENSION = 1 };
  explicit CostGrid(const Source& source) : source_(source) {}
  void GetValue(int row, int column, double* value) const {
    *value = 1.0 - source_.at(column, row);
  }

 private:
  const Source& source_;
};

// One residual per point: w / sqrt(n) * (1 - S(T p)), with S bicubic between cell centres.
template <typename Source>
class OccupiedSpaceCost {
 public:
  OccupiedSpaceCost(double weight, const std::vector<Eigen::Vector2d>& points, const Source& source)
      : scale_(weight / std::sqrt(static_cast<double>(points.size()))),
        points_(points),
        source_(source),
        adapter_(source_),
        interpolator_(adapter_) {}

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    const double inv = 1.0 / source_.resolution();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const T x = pose[0] + c * points_[i].x() - s * points_[i].y();
      const T y = pose[1] + s * points_[i].x() + c * points_[i].y();
      // Continuous cell coordinates with integers at cell centres.
      const T gx = (x - source_.origin().x()) * inv - 0.5;
      const T gy = (y - source_.origin().y()) * inv - 0.5;
      interpolator_.Evaluate(gy, gx, &residual[i]);
      residual[i] = scale_ * residual[i];
    }
    return true;
  }

 private:
  double scale_;
  const std::vector<Eigen::Vector2d>& points_;
  Source source_;
  CostGrid<Source> adapter_;
  ceres::BiCubicInterpolator<CostGrid<Source>> interpolator_;
};

// Pulls x, y towards a target translation [m].
struct TranslationCost {
  double weight, x, y;
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = weight * (pose[0] - x);
    residual[1] = weight * (pose[1] - y);
    return true;
  }
};

// Pulls yaw towards a target [rad].
struct RotationCost {
  double weight, yaw;
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = weight * (pose[2] - yaw);
    return true;
  }
};

template <typename Source>
MatchResult solve(const Source& source, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& target, const Pose2& initial, const CeresMatchOptions& o) {
  MatchResult out;
  out.pose = initial;
  // Continuous yaw near the initial one, so the rotation term needs no wrapping.
  double pose[3] = {initial.x, initial.y, initial.yaw};
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<OccupiedSpaceCost<Source>, ceres::DYNAMIC, 3>(
          new OccupiedSpaceCost<Source>(o.occupied_weight, points, source),
          static_cast<int>(points.size())),
      nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TranslationCost, 2, 3>(
                               new TranslationCost{o.translation_weight, target.x, target.y}),
                           nullptr, pose);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RotationCost, 1, 3>(
                               new RotationCost{o.rotation_weight, initial.yaw}),
                           nullptr, pose);
  ceres::Solver::Options options;
  options.max_num_iterations = o.max_iterations;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.pose = Pose2{pose[0], pose[1], wrap_angle(pose[2])};
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.cost = summary.final_cost;
  return out;
}

}  // namespace

MatchResult match_ceres(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& target, const Pose2& initial, const CeresMatchOptions& o) {
  if (points.empty() || grid.empty()) return MatchResult{initial};
  MatchResult out = solve(ProbabilitySource{grid}, points, target, initial, o);
  out.score = match_score(grid, points, out.pose);
  return out;
}

MatchResult match_ceres(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& target, const Pose2& initial, const CeresMatchOptions& o) {
  if (points.empty() || field.empty()) return MatchResult{initial};
  MatchResult out = solve(FieldSource{field}, points, target, initial, o);
  out.score = field_score(field, points, out.pose);
  return out;
}

}  // namespace agrimap::afpcp
