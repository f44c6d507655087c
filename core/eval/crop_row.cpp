#include "eval/crop_row.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace agrimap::eval {

bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

Expected<CropRowMetrics> compute_crop_row_metrics(const OccupancyGrid& grid,
                                                  const std::vector<Eigen::Vector2d>& polygon,
                                                  const CropRowOptions& options) {
  if (!grid.valid()) return Error{"occupancy grid is invalid (size, resolution or values)"};
  if (polygon.size() < 3) return Error{"row polygon needs at least 3 vertices"};
  const double bin = options.bin_width > 0.0 ? options.bin_width : grid.resolution();
  const GridGeometry& g = grid.geometry;

  // Polygon in continuous cell coordinates; scan only its bounding box.
  std::vector<Eigen::Vector2d> poly_cells;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector2d& v : polygon) {
    if (!v.allFinite()) return Error{"row polygon has a non-finite vertex"};
    poly_cells.push_back(g.world_to_grid(v));
    lo = lo.cwiseMin(poly_cells.back());
    hi = hi.cwiseMax(poly_cells.back());
  }
  const auto cell = [](double v) { return static_cast<int>(std::floor(std::clamp(v, -1.0, 1e9))); };
  const int x0 = std::max(0, cell(lo.x())), y0 = std::max(0, cell(lo.y()));
  const int x1 = std::min(g.width - 1, cell(hi.x())), y1 = std::min(g.height - 1, cell(hi.y()));

  std::vector<Eigen::Vector2d> centres;  // map frame [m]
  std::vector<bool> occupied;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (!point_in_polygon(Eigen::Vector2d(cx + 0.5, cy + 0.5), poly_cells)) continue;
      centres.push_back(g.cell_centre(cx, cy));
      occupied.push_back(grid.at(cx, cy) >= options.occupied_threshold);
    }
  }
  if (centres.empty()) return Error{"row polygon covers no cell centre of the grid"};

  CropRowMetrics m;
  m.polygon_cells = centres.size();
  m.occupied_cells = static_cast<std::size_t>(std::count(occupied.begin(), occupied.end(), true));
  if (options.axis) {
    if (!(options.axis->norm() > 0.0)) return Error{"row axis must be a non-zero vector"};
    m.axis = options.axis->normalized();
  } else {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& c : centres) mean += c;
    mean /= static_cast<double>(centres.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& c : centres) cov += (c - mean) * (c - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    m.axis = eig.eigenvectors().col(1);  // largest eigenvalue last
    if (eig.eigenvalues()(1) < 1.5 * eig.eigenvalues()(0)) {
      m.warnings.push_back("row polygon is nearly as wide as long: its axis is ill-defined");
    }
  }
  if (m.axis.x() < 0.0 || (m.axis.x() == 0.0 && m.axis.y() < 0.0)) m.axis = -m.axis;

  // Bins start half a cell before the first cell centre, so cell centres never sit on a bin
  // edge when the bin is a whole number of cells.
  std::vector<double> s(centres.size());
  for (std::size_t k = 0; k < centres.size(); ++k) s[k] = m.axis.dot(centres[k]);
  const double s_min = *std::min_element(s.begin(), s.end());
  std::vector<bool> bin_occupied;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const auto b =
        static_cast<std::size_t>(std::floor((s[k] - s_min + 0.5 * grid.resolution()) / bin));
    if (b >= bin_occupied.size()) bin_occupied.resize(b + 1, false);
    if (occupied[k]) bin_occupied[b] = true;
  }
  m.polygon_length = static_cast<double>(bin_occupied.size()) * bin;
  const auto first = std::find(bin_occupied.begin(), bin_occupied.end(), true);
  if (first == bin_occupied.end()) {
    m.warnings.push_back("no occupied cell inside the row polygon");
    return m;
  }
  const auto last = std::find(bin_occupied.rbegin(), bin_occupied.rend(), true).base() - 1;
  m.row_length = static_cast<double>(last - first + 1) * bin;
  std::size_t run = 0, longest = 0;
  for (auto it = first; it <= last; ++it) {
    run = *it ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  m.max_gap = static_cast<double>(longest) * bin;
  return m;
}

}  // namespace agrimap::eval
