#include "geometry_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

namespace agrimap::maize {

namespace {

// Centroid and covariance eigen decomposition (ascending eigenvalues).
bool principal_axes(const Points& pts, Eigen::Vector3d* mean, Eigen::Matrix3d* axes) {
  if (pts.empty()) return false;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& p : pts) m += p;
  m /= static_cast<double>(pts.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) c += (p - m) * (p - m).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  *mean = m;
  *axes = es.eigenvectors();
  return true;
}

}  // namespace

bool fit_plane_lsq(const Points& pts, Plane* plane) {
  Eigen::Vector3d m;
  Eigen::Matrix3d axes;
  if (pts.size() < 3 || !principal_axes(pts, &m, &axes)) return false;
  Eigen::Vector3d n = axes.col(0);
  if (n.z() < 0) n = -n;
  if (n.z() < 1e-6) return false;
  plane->n = n;
  plane->d = -n.dot(m);
  return true;
}

bool fit_plane_ransac(const Points& pts, double threshold, int iterations, double max_tilt,
                      std::uint64_t seed, Plane* plane) {
  if (pts.size() < 3) return false;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  const double min_nz = std::cos(max_tilt);
  std::size_t best = 0;
  Plane best_plane;
  for (int it = 0; it < iterations; ++it) {
    const auto &a = pts[pick(rng)], &b = pts[pick(rng)], &c = pts[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.z() < 0) n = -n;
    if (n.z() < min_nz) continue;
    const double d = -n.dot(a);
    std::size_t count = 0;
    for (const auto& p : pts) count += std::abs(n.dot(p) + d) < threshold;
    if (count > best) {
      best = count;
      best_plane = {n, d};
    }
  }
  if (best < 3) return false;
  Points in;
  for (const auto& p : pts) {
    if (std::abs(best_plane.distance(p)) < threshold) in.push_back(p);
  }
  Plane refined;
  *plane = fit_plane_lsq(in, &refined) && refined.n.z() >= min_nz ? refined : best_plane;
  return true;
}

bool fit_line_ransac(const Points& pts, double threshold, int iterations, double max_tilt,
                     std::uint64_t seed, Line* line, std::vector<int>* inliers) {
  if (pts.size() < 2) return false;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  const double min_dz = std::cos(max_tilt);
  std::size_t best = 0;
  Line best_line;
  for (int it = 0; it < iterations; ++it) {
    const auto &a = pts[pick(rng)], &b = pts[pick(rng)];
    Eigen::Vector3d v = b - a;
    if (v.norm() < 0.02) continue;  // two points too close give no direction
    v.normalize();
    if (v.z() < 0) v = -v;
    if (v.z() < min_dz) continue;
    const Line l{a, v};
    std::size_t count = 0;
    for (const auto& p : pts) count += l.distance(p) < threshold;
    if (count > best) {
      best = count;
      best_line = l;
    }
  }
  if (best < 2) return false;
  Points in;
  std::vector<int> idx;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (best_line.distance(pts[i]) < threshold) {
      in.push_back(pts[i]);
      idx.push_back(static_cast<int>(i));
    }
  }
  Eigen::Vector3d m;
  Eigen::Matrix3d axes;
  *line = best_line;
  if (in.size() >= 3 && principal_axes(in, &m, &axes)) {
    Eigen::Vector3d v = axes.col(2);
    if (v.z() < 0) v = -v;
    if (v.z() >= min_dz) *line = {m, v};
  }
  if (inliers) *inliers = std::move(idx);
  return true;
}

void quartiles(std::vector<double> v, double* q1, double* q3) {
  if (v.empty()) {
    *q1 = *q3 = 0.0;
    return;
  }
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
  };
  *q1 = at(0.25);
  *q3 = at(0.75);
}

}  // namespace agrimap::maize
