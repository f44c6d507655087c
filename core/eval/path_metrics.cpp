#include "eval/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace agrimap::eval {
namespace {

using Interval = std::pair<double, double>;
using Segment = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

bool finite(const std::vector<Polyline>& lines, std::size_t* vertices) {
  *vertices = 0;
  for (const Polyline& l : lines) {
    for (const Eigen::Vector2d& v : l) {
      if (!v.allFinite()) return false;
      ++*vertices;
    }
  }
  return true;
}

// x-range where the horizontal line y = c cuts the capsule {q : |q - ab| <= r}. The capsule
// is convex, so the cut is one interval: the hull of the cuts of its two end discs and of its
// rectangle a +- r n ... b +- r n.
bool capsule_cut(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, double c,
                 Interval* out) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector2d& p : {a, b}) {
    const double dy = c - p.y();
    if (std::abs(dy) > r) continue;
    const double h = std::sqrt(r * r - dy * dy);
    lo = std::min(lo, p.x() - h);
    hi = std::max(hi, p.x() + h);
  }
  const Eigen::Vector2d d = b - a;
  if (d.norm() > 0.0) {
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized() * r;
    const Eigen::Vector2d corner[4] = {a + n, b + n, b - n, a - n};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& p = corner[k];
      const Eigen::Vector2d& q = corner[(k + 1) % 4];
      if ((p.y() - c) * (q.y() - c) > 0.0 || p.y() == q.y()) continue;
      const double x = p.x() + (c - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  *out = {lo, hi};
  return lo <= hi;
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace

double distance_to_polyline(const Eigen::Vector2d& p, const Polyline& polyline) {
  if (polyline.empty()) return std::numeric_limits<double>::infinity();
  if (polyline.size() == 1) return (polyline[0] - p).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    best = std::min(best, distance_to_segment(p, polyline[i - 1], polyline[i]));
  }
  return best;
}

std::vector<Eigen::Vector2d> sample_polyline(const Polyline& polyline, double spacing) {
  std::vector<Eigen::Vector2d> samples;
  if (polyline.empty() || !(spacing > 0.0)) return samples;
  samples.push_back(polyline.front());
  std::size_t k = 1;    // index of the next sample, at arc length k * spacing
  double walked = 0.0;  // arc length at vertex i - 1
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d d = polyline[i] - polyline[i - 1];
    const double len = d.norm();
    const double tol = 1e-9 * std::max(1.0, walked + len);  // keep an exact end vertex
    while (len > 0.0 && static_cast<double>(k) * spacing <= walked + len + tol) {
      const double t = std::clamp((static_cast<double>(k) * spacing - walked) / len, 0.0, 1.0);
      samples.push_back(polyline[i - 1] + t * d);
      ++k;
    }
    walked += len;
  }
  return samples;
}

Expected<RaocResult> compute_raoc(const std::vector<Polyline>& paths, double tool_width,
                                  const BinaryMask& non_drivable, const RaocOptions& options) {
  std::size_t vertices = 0;
  if (!finite(paths, &vertices)) return Error{"path has a non-finite vertex"};
  if (vertices == 0) return Error{"path has no vertex"};
  if (!(tool_width > 0.0)) return Error{"rAoC tool width must be > 0 m"};
  if (!(options.resolution > 0.0)) return Error{"rAoC raster resolution must be > 0 m"};
  const double r = 0.5 * tool_width, res = options.resolution;

  // Segments (a point is a zero-length segment) and the bounding box of their capsules.
  std::vector<Segment> segments;
  double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  for (const Polyline& l : paths) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (i > 0 || l.size() == 1) segments.emplace_back(l[i > 0 ? i - 1 : 0], l[i]);
      y_lo = std::min(y_lo, l[i].y() - r);
      y_hi = std::max(y_hi, l[i].y() + r);
    }
  }
  // Refuse work that would not finish: the sweep visits rows x segments and covered cells.
  double swept = 0.0;  // [m^2] upper bound of the buffered area
  for (const auto& [a, b] : segments) swept += (b - a).norm() * 2.0 * r + 3.1416 * r * r;
  if ((y_hi - y_lo) / res > 1e8 || swept / (res * res) > 2e9) {
    return Error{"rAoC raster too fine for the path extent; use a coarser resolution"};
  }
  // Raster anchored at multiples of res: cell k spans [k res, (k + 1) res), centre (k + .5) res.
  const auto first_row = static_cast<long long>(std::floor(y_lo / res));
  const auto last_row = static_cast<long long>(std::floor(y_hi / res));
  std::size_t covered = 0, collision = 0, outside = 0;
  std::vector<Interval> cuts;
  for (long long row = first_row; row <= last_row; ++row) {
    const double y = (static_cast<double>(row) + 0.5) * res;
    cuts.clear();
    Interval cut;
    for (const auto& [a, b] : segments) {
      if (std::min(a.y(), b.y()) - r > y || std::max(a.y(), b.y()) + r < y) continue;
      if (capsule_cut(a, b, r, y, &cut)) cuts.push_back(cut);
    }
    std::sort(cuts.begin(), cuts.end());
    // Union of the cuts, then every cell centre inside it once.
    long long done = std::numeric_limits<long long>::min();  // last column counted
    for (const Interval& iv : cuts) {
      const auto k0 = std::max(done + 1, static_cast<long long>(std::ceil(iv.first / res - 0.5)));
      const auto k1 = static_cast<long long>(std::floor(iv.second / res - 0.5));
      for (long long k = k0; k <= k1; ++k) {
        const std::uint8_t v =
            non_drivable.value_at(Eigen::Vector2d((static_cast<double>(k) + 0.5) * res, y));
        if (v == BinaryMask::kUnknown) {
          ++outside;
          if (!options.outside_is_non_drivable) continue;
        }
        ++covered;
        if (v != 0) ++collision;
      }
      done = std::max(done, k1);
    }
  }
  RaocResult out;
  const double cell_area = res * res;
  out.resolution = res;
  out.covered_area = static_cast<double>(covered) * cell_area;
  out.collision_area = static_cast<double>(collision) * cell_area;
  out.outside_area = static_cast<double>(outside) * cell_area;
  if (covered == 0) return Error{"the buffered path lies entirely outside the labelled area"};
  out.raoc = out.collision_area / out.covered_area;
  if (outside > 0) {
    out.warnings.push_back(
        std::string("part of the buffered path lies outside the labelled area") +
        (options.outside_is_non_drivable ? " (counted as collision)" : " (left out)"));
  }
  return out;
}

Expected<LaneDeviationResult> compute_lane_deviation(const std::vector<Polyline>& paths,
                                                     const std::vector<Polyline>& reference_lanes,
                                                     const LaneDeviationOptions& options) {
  std::size_t path_vertices = 0, ref_vertices = 0;
  if (!finite(paths, &path_vertices) || !finite(reference_lanes, &ref_vertices)) {
    return Error{"path or reference lane has a non-finite vertex"};
  }
  if (path_vertices == 0) return Error{"path has no vertex"};
  if (ref_vertices == 0) return Error{"reference lanes have no vertex"};
  if (!(options.sample_spacing > 0.0)) return Error{"sample spacing must be > 0 m"};
  LaneDeviationResult r;
  std::vector<double> distances;
  for (const Polyline& path : paths) {
    for (const Eigen::Vector2d& p : sample_polyline(path, options.sample_spacing)) {
      double d = std::numeric_limits<double>::infinity();
      for (const Polyline& lane : reference_lanes) d = std::min(d, distance_to_polyline(p, lane));
      if (d > options.max_distance) {
        ++r.beyond_max;
        continue;
      }
      distances.push_back(d);
    }
  }
  if (distances.empty()) {
    return Error{"all " + std::to_string(r.beyond_max) +
                 " path samples are farther than max_distance from every reference lane"};
  }
  r.distances = compute_statistics(distances);
  r.mae = r.distances.mean;
  r.rmse = r.distances.rmse;
  if (r.beyond_max > 0) {
    r.warnings.push_back(std::to_string(r.beyond_max) +
                         " path samples beyond max_distance were left out");
  }
  return r;
}

}  // namespace agrimap::eval
