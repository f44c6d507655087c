// Real-time correlative scan-to-submap matcher of the local trajectory builder (Cartographer,
// Hess et al. 2016); the Ceres refinement that follows it is in ceres_matcher.h. Points are in the
// base frame [m]; poses are T_grid_base in the grid's frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry2d.h"
#include "model/trajectory.h"
#include "probability_grid.h"

namespace agrimap::afpcp {

class ScoreField;

// Outcome of a scan match, with its status.
struct MatchResult {
  Pose2 pose;              // T_grid_base found
  double score = 0.0;      // mean probability of the points at `pose`, in [0, 1]
  bool converged = false;  // Ceres: the solver converged; searches: a candidate was found
  int iterations = 0;      // Ceres iterations
  double cost = 0.0;       // Ceres final cost
};

// Real-time correlative search window and the cost of leaving the prediction.
struct CorrelativeOptions {
  double linear_window = 0.1;              // [m] +- in x and y
  double angular_window = 20.0 * kDegree;  // [rad] +- in yaw
  double translation_cost = 0.1;           // [1/m]
  double rotation_cost = 0.1;              // [1/rad]
};

// Yaw step [rad] that moves the farthest point by about one cell: acos(1 - r^2 / (2 d^2)).
double angular_search_step(double resolution, const std::vector<Eigen::Vector2d>& points);

// Exhaustive search over yaw steps and whole-cell translations around `initial`; each
// candidate scores mean probability * exp(-(|t| c_t + |yaw| c_r)^2).
MatchResult match_correlative(const ProbabilityGrid& grid,
                              const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                              const CorrelativeOptions& options);

// The same on a score field.
MatchResult match_correlative(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                              const Pose2& initial, const CorrelativeOptions& options);

// Mean matching probability of `points` at `pose` (nearest cell).
double match_score(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                   const Pose2& pose);

}  // namespace agrimap::afpcp
