// Ceres refinement of a scan match (Cartographer, Hess et al. 2016, Sec. IV): the
// occupied-space cost on a bicubic interpolation of the grid (or of a score field) plus
// translation and rotation terms that hold the pose near a target. Points are in the base
// frame [m]; poses are T_grid_base in the grid's frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "correlative_matcher.h"
#include "probability_grid.h"

namespace agrimap::afpcp {

class ScoreField;

// Weights of the Ceres scan matcher's three cost terms.
struct CeresMatchOptions {
  double occupied_weight = 1.0;      // of (1 - P(T p)) over the points, bicubic P
  double translation_weight = 10.0;  // of the x, y offset from `target`
  double rotation_weight = 40.0;     // of the yaw offset from `initial`
  int max_iterations = 20;
};

// Minimises the occupied-space cost on a bicubic interpolation of the grid plus the
// translation (to `target`) and rotation (to `initial`) terms, starting at `initial`.
MatchResult match_ceres(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& target, const Pose2& initial,
                        const CeresMatchOptions& options);

// The same on a score field (e.g. a likelihood field); score = field_score at the result.
MatchResult match_ceres(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& target, const Pose2& initial,
                        const CeresMatchOptions& options);

}  // namespace agrimap::afpcp
