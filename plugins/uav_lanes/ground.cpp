#include "ground.h"

#include <cmath>

namespace agrimap::uav {
namespace {

// CSF's ground against the input's class 2, as metrics (precision, recall, accuracy).
void report_against_labels(const PointCloudFrame& in, const std::vector<std::uint8_t>& ground,
                           pipeline::Context& ctx) {
  if (in.labels.size() != ground.size()) return;
  double tp = 0, fp = 0, fn = 0, tn = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const bool truth = in.labels[i] == kClassGround;
    tp += ground[i] && truth, fp += ground[i] && !truth;
    fn += !ground[i] && truth, tn += !ground[i] && !truth;
  }
  if (tp + fn == 0) return;  // the source has no ground class
  ctx.metric("precision_vs_class2", tp + fp > 0 ? tp / (tp + fp) : 0.0);
  ctx.metric("recall_vs_class2", tp / (tp + fn));
  ctx.metric("accuracy_vs_class2", (tp + tn) / (tp + fp + fn + tn));
}

}  // namespace

Expected<GroundResult> filter_ground(const PointCloudFrame& in, const GroundOptions& o,
                                     pipeline::Context& ctx) {
  if (!in.cloud) return Error{"ground: the frame has no cloud"};
  if (!(o.unit_m > 0)) return Error{"ground: unit_m must be > 0"};
  const bool scale = o.unit_m != 1.0;
  if (scale && !in.georef.metres_per_unit.isOnes()) {
    return Error{"ground: the cloud's CRS gives its unit (" + in.georef.unit +
                 "), already converted to metres: leave unit_m at 1"};
  }
  const auto& pts = in.cloud->points;
  std::vector<float> metres;  // x y z [m] of every point when scaled
  if (scale) {
    metres.reserve(3 * pts.size());
    for (const auto& p : pts) {
      for (float v : {p.x, p.y, p.z}) metres.push_back(static_cast<float>(v * o.unit_m));
    }
  }
  csf::PointView view{pts.empty() ? nullptr : &pts[0].x, pts.size(), sizeof(pts[0])};
  if (scale) view = {metres.data(), pts.size(), 3 * sizeof(float)};
  TiledCsfResult tiled = run_csf_tiled(view, o.csf, o.tiles, [&](int it, int total) {
    ctx.progress(static_cast<double>(it) / total, "cloth simulation");
    return !ctx.cancelled();
  });
  csf::CsfResult& r = tiled.csf;
  if (r.cancelled) return Error{"cancelled"};
  if (!r.ok()) return Error{"ground: " + r.error};
  for (const auto& w : r.warnings) ctx.warn(w);
  report_against_labels(in, r.ground, ctx);
  pcl::Indices kept;
  kept.reserve(pts.size());
  GroundResult out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const float* p = view.at(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (p[2] - r.cloth.height_at(p[0], p[1]) > o.max_height) continue;
    kept.push_back(static_cast<int>(i));
  }
  out.dropped = pts.size() - kept.size();
  out.cloud = subset_points(in, kept);
  if (scale) {
    auto cloud = std::make_shared<Cloud>(*out.cloud.cloud);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const float* m = view.at(static_cast<std::size_t>(kept[k]));
      cloud->points[k].x = m[0], cloud->points[k].y = m[1], cloud->points[k].z = m[2];
    }
    out.cloud.cloud = std::move(cloud);
    out.cloud.georef.metres_per_unit = Eigen::Vector3d::Constant(o.unit_m);
  }
  out.cloud.labels.resize(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const bool g = r.ground[static_cast<std::size_t>(kept[k])];
    out.cloud.labels[k] = g ? kClassGround : kClassOther;
    out.ground += g;
  }
  out.cloth = std::move(r.cloth);
  out.iterations = r.iterations;
  out.tiles = tiled.tiles;
  out.converged = r.converged;
  if (!out.converged) {
    ctx.warn("the cloth did not settle in " + std::to_string(o.csf.iterations) + " iterations");
  }
  return out;
}

}  // namespace agrimap::uav
