#include "stalks.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "dbscan.h"
#include "kdtree.h"

namespace agrimap::maize {

namespace {

double wrap(double v, double spacing) { return v - spacing * std::round(v / spacing); }

struct Grower {
  const KdTree& tree;
  const StalkOptions& o;
  std::vector<int> nb;

  // Box method: the points in a box_size x box_size x box_height box one step above or below
  // the seed; their mean is the next seed.
  bool step_box(Eigen::Vector3f* s, float dir, std::set<int>* members) {
    const Eigen::Vector3f c = *s + Eigen::Vector3f(0, 0, dir * static_cast<float>(o.box_height));
    const float hx = static_cast<float>(o.box_size / 2), hz = static_cast<float>(o.box_height / 2);
    tree.radius(c, std::sqrt(2 * hx * hx + hz * hz), &nb);
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int n = 0;
    for (int i : nb) {
      const Eigen::Vector3f d = tree.points()[i] - c;
      if (std::abs(d.x()) > hx || std::abs(d.y()) > hx || std::abs(d.z()) > hz) continue;
      sum += tree.points()[i];
      members->insert(i);
      ++n;
    }
    if (n < 2) return false;
    *s = Eigen::Vector3f(sum.x() / n, sum.y() / n, c.z());
    return true;
  }

  // Median-direction method (Jin et al.): the component-wise median of the unit vectors to the
  // points within R_d in the growing half space; the seed moves R_d along it.
  bool step_median(Eigen::Vector3f* s, float dir, std::set<int>* members) {
    const float rd = static_cast<float>(o.growth_radius);
    tree.radius(*s, rd, &nb);
    std::vector<float> ux, uy, uz;
    for (int i : nb) {
      const Eigen::Vector3f d = tree.points()[i] - *s;
      members->insert(i);
      if (d.norm() < 0.2f * rd || d.z() * dir <= 0) continue;
      const Eigen::Vector3f u = d.normalized();
      ux.push_back(u.x());
      uy.push_back(u.y());
      uz.push_back(u.z());
    }
    if (ux.size() < 2) return false;
    auto median = [](std::vector<float>& v) {
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    Eigen::Vector3f m(median(ux), median(uy), median(uz));
    if (m.norm() < 1e-3f) return false;
    *s += rd * m.normalized();
    return true;
  }

  void grow(Eigen::Vector3f start, std::set<int>* members) {
    for (const float dir : {-1.0f, 1.0f}) {
      Eigen::Vector3f s = start;
      int misses = 0;
      for (int k = 0; k < 200; ++k) {
        const bool ok =
            o.grow == GrowMethod::kBox ? step_box(&s, dir, members) : step_median(&s, dir, members);
        if (ok) {
          misses = 0;
        } else {
          // Between two rings: step on vertically up to max_gap times before giving up.
          if (++misses > o.max_gap) break;
          const double step = o.grow == GrowMethod::kBox ? o.box_height : o.growth_radius;
          s.z() += dir * static_cast<float>(step);
        }
        // Stop at the ground (formula: the lowest limit) or at the height limit.
        const float ds = s.z() - start.z();
        const double h = o.seed_height + ds;
        if ((dir < 0 && h < 0.02) || (dir > 0 && h > o.max_height)) break;
      }
    }
  }
};

}  // namespace

namespace {

// Centres within `tolerance` of the planting lines at direction `angle` [rad] from x, for the
// best offset across them (by voting over every centre, then the inliers' mean); `spread`
// receives the inliers' summed distance from their lines.
std::size_t vote_rows(const std::vector<Eigen::Vector3f>& centres, double angle, double spacing,
                      double tolerance, double* offset, double* spread) {
  const double nx = -std::sin(angle), ny = std::cos(angle);
  std::vector<double> u;
  u.reserve(centres.size());
  for (const auto& c : centres) u.push_back(nx * c.x() + ny * c.y());
  std::size_t best = 0;
  for (const double a : u) {
    const double off = wrap(a, spacing);
    std::size_t n = 0;
    for (const double b : u) n += std::abs(wrap(b - off, spacing)) < tolerance;
    if (n > best) {
      best = n;
      *offset = off;
    }
  }
  double sum = 0.0;
  for (const double b : u) {
    const double r = wrap(b - *offset, spacing);
    if (std::abs(r) < tolerance) sum += r;
  }
  if (best > 0) *offset += sum / static_cast<double>(best);
  *spread = 0.0;
  for (const double b : u) {
    const double r = std::abs(wrap(b - *offset, spacing));
    if (r < tolerance) *spread += r;
  }
  return best;
}

}  // namespace

PlantingLines fit_planting_lines(const std::vector<Eigen::Vector3f>& centres, double spacing,
                                 double tolerance, double max_angle, std::vector<bool>* on_row) {
  PlantingLines best;
  std::size_t most = 0;
  double least = 0.0;  // spread of the best
  // Coarse angles from 0 outwards, then a fine search around the best: a 1 deg error moves a centre
  // 10 m away 0.17 m across, more than the tolerance.
  constexpr double kCoarse = 0.0174533, kFine = 0.00174533;  // 1 deg, 0.1 deg
  // More centres on the rows win; among as many, the tighter fit.
  auto consider = [&](double angle) {
    double off = 0.0, spread = 0.0;
    const std::size_t n = vote_rows(centres, angle, spacing, tolerance, &off, &spread);
    if (n > most || (n == most && n > 0 && spread < least - 1e-9)) {
      most = n;
      least = spread;
      best = {angle, off};
    }
  };
  consider(0.0);
  const int coarse = static_cast<int>(std::floor(max_angle / kCoarse + 1e-9));
  for (int k = 1; k <= coarse; ++k) {
    consider(k * kCoarse);
    consider(-k * kCoarse);
  }
  if (max_angle > 0) {
    const double centre = best.angle;
    for (int k = -9; k <= 9; ++k) {
      const double a = centre + k * kFine;
      if (k != 0 && std::abs(a) <= max_angle) consider(a);
    }
  }
  const double nx = -std::sin(best.angle), ny = std::cos(best.angle);
  on_row->assign(centres.size(), false);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double u = nx * centres[i].x() + ny * centres[i].y();
    (*on_row)[i] = std::abs(wrap(u - best.offset, spacing)) < tolerance;
  }
  return best;
}

StalkResult find_stalks(const Cloud& level, const GroundResult& ground, const StalkOptions& o) {
  StalkResult res;
  std::vector<Eigen::Vector3f> pts;
  std::vector<double> height;
  for (std::size_t i = 0; i < level.size(); ++i) {
    if (i < ground.ground.size() && ground.ground[i]) continue;
    const Eigen::Vector3f p(level[i].x, level[i].y, level[i].z);
    pts.push_back(p);
    height.push_back(ground.height(p.cast<double>()));
  }
  // Seeds: the slice at seed_height over the local plane, clustered.
  std::vector<int> slice_idx;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(height[i] - o.seed_height) <= o.seed_thickness / 2) {
      slice_idx.push_back(static_cast<int>(i));
      res.seed_points.push_back(pts[i]);
    }
  }
  const std::vector<int> label = dbscan(res.seed_points, o.eps, o.min_points);
  const int nc = label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
  res.clusters = nc;
  std::vector<Eigen::Vector3f> centres(static_cast<std::size_t>(nc), Eigen::Vector3f::Zero());
  std::vector<Eigen::Vector3f> lo(centres.size(), Eigen::Vector3f::Constant(1e9f));
  std::vector<Eigen::Vector3f> hi(centres.size(), Eigen::Vector3f::Constant(-1e9f));
  std::vector<int> count(centres.size(), 0);
  for (std::size_t i = 0; i < label.size(); ++i) {
    if (label[i] < 0) continue;
    const auto c = static_cast<std::size_t>(label[i]);
    centres[c] += res.seed_points[i];
    lo[c] = lo[c].cwiseMin(res.seed_points[i]);
    hi[c] = hi[c].cwiseMax(res.seed_points[i]);
    ++count[c];
  }
  for (std::size_t c = 0; c < centres.size(); ++c) centres[c] /= static_cast<float>(count[c]);
  std::vector<bool> on_row(centres.size(), true);
  if (o.check_rows && centres.size() >= 3) {
    fit_planting_lines(centres, o.row_spacing, o.row_tolerance, o.max_row_angle, &on_row);
  }
  KdTree tree(pts);
  Grower g{tree, o, {}};
  for (std::size_t c = 0; c < centres.size(); ++c) {
    const Eigen::Vector3f ext = hi[c] - lo[c];
    if (!on_row[c] || std::max(ext.x(), ext.y()) > o.max_seed_width) {
      ++res.off_rows;
      continue;
    }
    std::set<int> members;
    for (std::size_t i = 0; i < label.size(); ++i) {
      if (label[i] == static_cast<int>(c)) members.insert(slice_idx[i]);
    }
    g.grow(centres[c], &members);
    Points mp;
    std::vector<int> ids(members.begin(), members.end());
    for (int i : ids) mp.push_back(pts[static_cast<std::size_t>(i)].cast<double>());
    Stalk s;
    s.seed = centres[c];
    std::vector<int> in;
    if (static_cast<int>(mp.size()) < o.min_stalk_points ||
        !fit_line_ransac(mp, o.line_threshold, o.line_iterations, o.max_line_tilt, o.seed + c,
                         &s.line, &in) ||
        static_cast<int>(in.size()) < o.min_stalk_points) {
      ++res.too_small;
      continue;
    }
    if (o.vertical_lines) {  // the inliers' mean, straight up in the level frame
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (int k : in) m += mp[static_cast<std::size_t>(k)];
      s.line = {m / static_cast<double>(in.size()), Eigen::Vector3d::UnitZ()};
    }
    // The line's point at the seed's height, and the inliers' extent.
    const double t = (static_cast<double>(centres[c].z()) - s.line.point.z()) / s.line.dir.z();
    s.line.point += t * s.line.dir;
    s.z_min = 1e9;
    s.z_max = -1e9;
    for (int k : in) {
      s.z_min = std::min(s.z_min, mp[static_cast<std::size_t>(k)].z());
      s.z_max = std::max(s.z_max, mp[static_cast<std::size_t>(k)].z());
      s.points.push_back(ids[static_cast<std::size_t>(k)]);
    }
    res.stalks.push_back(std::move(s));
  }
  // Indices so far are into the non-ground points: map them back to `level`.
  std::vector<int> to_level;
  for (std::size_t i = 0; i < level.size(); ++i) {
    if (!(i < ground.ground.size() && ground.ground[i])) to_level.push_back(static_cast<int>(i));
  }
  for (auto& s : res.stalks) {
    for (int& k : s.points) k = to_level[static_cast<std::size_t>(k)];
  }
  return res;
}

}  // namespace agrimap::maize
