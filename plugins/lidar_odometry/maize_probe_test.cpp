// Why the GICP baseline comes up short along the maize row (issue 17): pairs of agrisim maize
// sweeps registered with the own solver from the true relative motion (and from zero motion),
// with parts of the sweep removed, with the sweep deskewed by the true motion, and with the
// LiDAR level. Prints the mean estimated / true motion along the row for docs/benchmarks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "gicp.h"
#include "io/dataset.h"
#include "maize_scene.h"
#include "model/cloud.h"
#include "track.h"

namespace agrimap::lidar_odometry {
namespace {

enum class Keep { kAll, kNoGround, kStalks };

struct Variant {
  const char* name;
  Keep keep = Keep::kAll;
  bool deskew = false;      // points moved to the sweep start by the true motion
  bool zero_guess = false;  // start from the identity instead of the true motion
};

// The sweep's points as the GICP pipeline filters them, optionally deskewed by `motion`
// (T_start_end of the sweep, [m], rotation; each point moved by its share time / period).
XyzCloudPtr scan(const PointCloudFrame& f, Keep keep, const Eigen::Isometry3d* motion) {
  Cloud kept;
  const Eigen::Quaterniond q(motion ? Eigen::Matrix3d(motion->rotation())
                                    : Eigen::Matrix3d::Identity());
  for (std::size_t i = 0; i < f.cloud->size(); ++i) {
    const auto cls = f.labels.empty() ? 0 : f.labels[i];
    if (keep == Keep::kNoGround && cls == 1) continue;  // agrisim Cls::kGround
    if (keep == Keep::kStalks && cls != 4) continue;    // agrisim Cls::kStem
    auto p = (*f.cloud)[i];
    if (motion) {
      const double s = p.time / 0.1;  // agrisim's 10 Hz sweep
      Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
      D.linear() = Eigen::Quaterniond::Identity().slerp(s, q).toRotationMatrix();
      D.translation() = s * motion->translation();
      p.getVector3fMap() = (D * p.getVector3fMap().cast<double>()).cast<float>();
    }
    kept.push_back(p);
  }
  return std::make_shared<XyzCloud>(voxel_downsample(finite_in_range(kept, 0.4, 100.0), 0.1));
}

// Mean of (estimated motion along the true direction) / (true motion) over sweep pairs.
double along_ratio(const std::filesystem::path& dir, double tilt_deg, const Variant& v) {
  auto ds = io::open_dataset((dir / "maize.bag").string());
  EXPECT_TRUE(ds.ok());
  auto truth = read_tum((dir / "ground_truth.tum").string());
  EXPECT_TRUE(truth.ok());
  SensorOptions sensor;
  sensor.tilt = tilt_deg * 3.14159265358979323846 / 180.0;
  const Eigen::Isometry3d B = base_to_sensor(sensor);
  pipeline::Context ctx;
  auto lidar_at = [&](std::size_t k, PointCloudFrame* f) {
    auto p = (*ds)->read("/rslidar_points", k, ctx);
    EXPECT_TRUE(p.ok());
    *f = *p->get<PointCloudFrame>();
    for (const auto& pose : truth->poses)
      if (std::abs(pose.stamp - f->stamp) < 1e-3) return Eigen::Isometry3d(pose.T_world_body * B);
    ADD_FAILURE() << "no true pose at " << f->stamp;
    return Eigen::Isometry3d::Identity();
  };
  GicpOptions o;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 20; k + 1 < 60; k += 4) {
    PointCloudFrame a, b;
    const Eigen::Isometry3d Ta = lidar_at(k, &a), Tb = lidar_at(k + 1, &b);
    const Eigen::Isometry3d M = Ta.inverse() * Tb;  // T_a_b, the true motion
    const auto sa = prepare_cloud(scan(a, v.keep, v.deskew ? &M : nullptr), 20);
    const auto sb = prepare_cloud(scan(b, v.keep, v.deskew ? &M : nullptr), 20);
    const auto r = align_own(*sb, *sa, v.zero_guess ? Eigen::Isometry3d::Identity() : M, o);
    const Eigen::Vector3d t = M.translation();
    sum += r.T_target_source.translation().dot(t.normalized()) / t.norm();
    ++n;
  }
  const double ratio = sum / std::max(n, 1);
  std::cout << "probe tilt " << tilt_deg << " " << v.name << ": estimated/true along " << ratio
            << " over " << n << " pairs\n";
  return ratio;
}

TEST(MaizeProbe, WhereTheGicpOptimumLies) {
  const auto tilted = simulate_maize("probe", {{"duration", 6.5}, {"growth_days", "48"}});
  const auto level =
      simulate_maize("probe0", {{"duration", 6.5}, {"growth_days", "48"}, {"tilt", 0.0}});
  const double all = along_ratio(tilted, -10.0, {"all points, true guess"});
  along_ratio(tilted, -10.0, {"all points, zero guess", Keep::kAll, false, true});
  const double no_ground = along_ratio(tilted, -10.0, {"ground removed", Keep::kNoGround});
  along_ratio(tilted, -10.0, {"stalks only", Keep::kStalks});
  const double deskewed = along_ratio(tilted, -10.0, {"deskewed", Keep::kAll, true});
  along_ratio(tilted, -10.0, {"ground removed, deskewed", Keep::kNoGround, true});
  const double level_all = along_ratio(level, 0.0, {"all points, true guess"});
  along_ratio(level, 0.0, {"deskewed", Keep::kAll, true});
  // Measured (2026-12-18): 0.720 all, 0.960 without the ground, 0.706 deskewed, 0.769 level.
  EXPECT_LT(all, 0.8);                        // biased even from the true motion
  EXPECT_GT(no_ground, 0.93);                 // the ground rings are the cause
  EXPECT_LT(std::abs(deskewed - all), 0.05);  // the skew is not
  EXPECT_LT(level_all, 0.85);                 // nor the tilt
}

}  // namespace
}  // namespace agrimap::lidar_odometry
