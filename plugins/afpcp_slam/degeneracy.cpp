#include "degeneracy.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstddef>

namespace agrimap::afpcp {
namespace {

constexpr int kMaxNeighbours = 8;     // each side, in beam order
constexpr double kMaxLineness = 0.1;  // smaller / larger eigenvalue of a straight piece

}  // namespace

Degeneracy scan_degeneracy(const std::vector<Eigen::Vector2d>& points, double radius) {
  Degeneracy d;
  const int n = static_cast<int>(points.size());
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d sum = points[i];
    Eigen::Matrix2d sq = points[i] * points[i].transpose();
    int count = 1;
    for (int dir : {-1, 1}) {
      for (int k = 1; k <= kMaxNeighbours; ++k) {
        const int j = i + dir * k;
        if (j < 0 || j >= n || (points[j] - points[i]).norm() > radius) break;
        sum += points[j];
        sq += points[j] * points[j].transpose();
        ++count;
      }
    }
    if (count < 4) continue;
    const Eigen::Vector2d mean = sum / count;
    const Eigen::Matrix2d cov = sq / count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    if (es.eigenvalues()(1) <= 0.0 || es.eigenvalues()(0) > kMaxLineness * es.eigenvalues()(1)) {
      continue;  // a corner or clutter: no single normal
    }
    const Eigen::Vector2d normal = es.eigenvectors().col(0);
    info += normal * normal.transpose();
    ++d.normals;
  }
  if (d.normals < 10) return d;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(info);
  d.weak_share = es.eigenvalues()(0) / info.trace();
  d.weak_direction = es.eigenvectors().col(0);
  return d;
}

std::string degeneracy_warning(const std::vector<double>& weak_shares) {
  constexpr double kDegenerate = 0.02;  // a straight corridor with some clutter
  std::size_t weak = 0;
  for (double w : weak_shares) weak += w < kDegenerate ? 1 : 0;
  if (weak_shares.empty() || weak * 20 < weak_shares.size()) return {};
  return std::to_string(weak) + " of " + std::to_string(weak_shares.size()) +
         " scans barely constrain one direction (a corridor or crop row with its ends out of "
         "range: weak share < 0.02); the scans do not observe their position along it, which "
         "comes from the prediction (odometry, or constant velocity without it)";
}

}  // namespace agrimap::afpcp
