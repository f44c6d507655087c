#include "loam_features.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace agrimap::lidar_odometry {

namespace {

struct Ring {
  std::vector<Eigen::Vector3f> p;  // in scan order (azimuth)
};

// Finite points within the range band, per ring, sorted by azimuth.
std::map<int, Ring> rings_of(const Cloud& cloud, const FeatureOptions& o, LoamFeatures* f) {
  std::map<int, std::vector<std::pair<float, Eigen::Vector3f>>> by_ring;
  const Eigen::Isometry3d T_base_lidar = base_to_sensor(o.sensor);
  for (const auto& q : cloud) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const Eigen::Vector3f v(q.x, q.y, q.z);
    const double r = v.norm();
    if (r < o.range_min || r > o.range_max) continue;
    ++f->in_range;
    if (o.remove_ground && (T_base_lidar * v.cast<double>()).z() < o.ground_height) {
      ++f->ground_removed;
      continue;
    }
    by_ring[q.ring].emplace_back(std::atan2(q.y, q.x), v);
    ++f->points;
  }
  std::map<int, Ring> out;
  for (auto& [ring, pts] : by_ring) {
    std::stable_sort(pts.begin(), pts.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Ring& r = out[ring];
    for (const auto& [a, v] : pts) r.p.push_back(v);
  }
  return out;
}

// Labels of one ring: 2 sharp, 1 less sharp, -1 flat, 0 less flat (A-LOAM's cloudLabel).
void label_ring(const Ring& ring, const FeatureOptions& o, XyzCloud& sharp, XyzCloud& less_sharp,
                XyzCloud& flat, XyzCloud& less_flat) {
  const int n = static_cast<int>(ring.p.size()), k = o.neighbours;
  if (n < 2 * k + 1 + o.sectors) return;
  std::vector<float> c(static_cast<std::size_t>(n), 0.0f);
  for (int i = k; i < n - k; ++i) {
    Eigen::Vector3f d = Eigen::Vector3f::Zero();
    for (int j = -k; j <= k; ++j) d += ring.p[static_cast<std::size_t>(i + j)];
    d -= static_cast<float>(2 * k + 1) * ring.p[static_cast<std::size_t>(i)];
    c[static_cast<std::size_t>(i)] = d.squaredNorm();
  }
  std::vector<int> label(static_cast<std::size_t>(n), 0);
  std::vector<bool> picked(static_cast<std::size_t>(n), false);
  // Neighbours of a picked point are excluded until a gap (> 0.05 m^2 between them, A-LOAM).
  auto exclude = [&](int i) {
    picked[static_cast<std::size_t>(i)] = true;
    for (int dir : {1, -1}) {
      for (int l = 1; l <= k; ++l) {
        const int a = i + dir * l, b = i + dir * (l - 1);
        if (a < 0 || a >= n) break;
        if ((ring.p[static_cast<std::size_t>(a)] - ring.p[static_cast<std::size_t>(b)])
                .squaredNorm() > 0.05f)
          break;
        picked[static_cast<std::size_t>(a)] = true;
      }
    }
  };
  auto push = [](XyzCloud& cl, const Eigen::Vector3f& v) {
    cl.push_back(pcl::PointXYZ(v.x(), v.y(), v.z()));
  };
  for (int s = 0; s < o.sectors; ++s) {
    const int sp = k + (n - 2 * k) * s / o.sectors, ep = k + (n - 2 * k) * (s + 1) / o.sectors;
    std::vector<int> idx(static_cast<std::size_t>(std::max(0, ep - sp)));
    std::iota(idx.begin(), idx.end(), sp);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
      return c[static_cast<std::size_t>(a)] < c[static_cast<std::size_t>(b)];
    });
    int sharp_n = 0;
    for (auto it = idx.rbegin(); it != idx.rend(); ++it) {
      const auto i = static_cast<std::size_t>(*it);
      if (picked[i] || c[i] <= o.edge_threshold) continue;
      if (++sharp_n > o.less_sharp_per_sector) break;
      label[i] = sharp_n <= o.sharp_per_sector ? 2 : 1;
      if (label[i] == 2) push(sharp, ring.p[i]);
      push(less_sharp, ring.p[i]);
      exclude(*it);
    }
    int flat_n = 0;
    for (const int ii : idx) {
      const auto i = static_cast<std::size_t>(ii);
      if (picked[i] || c[i] >= o.plane_threshold) continue;
      label[i] = -1;
      push(flat, ring.p[i]);
      exclude(ii);
      if (++flat_n >= o.flat_per_sector) break;
    }
  }
  for (int i = k; i < n - k; ++i) {
    if (label[static_cast<std::size_t>(i)] <= 0)
      push(less_flat, ring.p[static_cast<std::size_t>(i)]);
  }
}

}  // namespace

LoamFeatures extract_features(const PointCloudFrame& frame, const FeatureOptions& o) {
  LoamFeatures f;
  auto sharp = std::make_shared<XyzCloud>(), less_sharp = std::make_shared<XyzCloud>(),
       flat = std::make_shared<XyzCloud>(), less_flat = std::make_shared<XyzCloud>();
  f.sharp = sharp;
  f.less_sharp = less_sharp;
  f.flat = flat;
  f.less_flat = less_flat;
  if (!frame.cloud || frame.cloud->empty()) {
    f.warning = "empty sweep: no LOAM features";
    return f;
  }
  if (!frame.has_field("ring")) {
    f.warning =
        "the cloud has no 'ring' field: LOAM needs the scan lines for its curvature; no features";
    return f;
  }
  XyzCloud lf;
  for (const auto& [id, ring] : rings_of(*frame.cloud, o, &f)) {
    label_ring(ring, o, *sharp, *less_sharp, *flat, lf);
  }
  *less_flat = voxel_downsample(lf, o.less_flat_voxel);
  if (!f.usable()) {
    f.warning = "sweep with " + std::to_string(sharp->size()) + " edge and " +
                std::to_string(flat->size()) + " planar features";
  }
  return f;
}

}  // namespace agrimap::lidar_odometry
