#include "orchard.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/dataset.h"
#include "laser2d.h"
#include "model/laser_scan.h"
#include "orchard_pipeline.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"

namespace agrimap::agrisim {
namespace {

std::size_t returns_at(const std::string& variant, float height) {
  OrchardConfig c;
  c.variant = variant;
  const Orchard o = build_orchard(c);
  Laser2dConfig lc;
  std::mt19937_64 rng(1);
  std::size_t n = 0;
  for (double x = 2.0; x < 14.0; x += 0.5) {  // scans along the lane
    const SensorPoseFn pose = [&](double) {
      Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
      T.translation() = Eigen::Vector3f(static_cast<float>(x), 0.f, height);
      return T;
    };
    n += scan2d(o.scene, lc, pose, 0.0, rng).valid_count();
  }
  return n;
}

TEST(Orchard, MountingHeightChangesWhatTheLaserSees) {
  // At 0.4 m the laser sees trunks and posts only; at 1.2 m the apple crowns fill the view.
  const std::size_t apple_low = returns_at("apple", 0.4f), apple_high = returns_at("apple", 1.2f);
  const std::size_t vine_low = returns_at("vineyard", 0.4f);
  EXPECT_GT(apple_high, 3 * apple_low);
  EXPECT_LT(vine_low, apple_low);  // thin vine trunks
  EXPECT_GT(vine_low, 0u);
}

TEST(Orchard, ScanGeometryFollowsTheTim310) {
  OrchardConfig c;
  const Orchard o = build_orchard(c);
  std::mt19937_64 rng(1);
  const SensorPoseFn still = [](double) { return Eigen::Isometry3f::Identity(); };
  const agrimap::LaserScan s = scan2d(o.scene, Laser2dConfig{}, still, 0.0, rng);
  EXPECT_EQ(s.size(), 271u);
  EXPECT_NEAR(s.angle_min, -135.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(s.angle_max(), 135.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(s.scan_time, 1.0 / 15.0, 1e-12);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::isfinite(s.ranges[i])) {
      EXPECT_LE(s.ranges[i], 4.0f);
    }
  }
}

TEST(Orchard, PipelineWritesABagOfLaserScans) {
  agrimap::pipeline::Session session(
      make_orchard_pipeline(),
      std::make_shared<agrimap::pipeline::MemoryFrameSource>(
          std::vector<agrimap::pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  ASSERT_TRUE(session.set_params({{"row_length", 4.0}, {"speed", 1.0}}).empty());
  ASSERT_EQ(session.run().state, agrimap::pipeline::RunState::kDone);
  const auto dir =
      std::filesystem::temp_directory_path() / ("agrisim_orchard_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto* rec = session.products().at("recording").get<agrimap::pipeline::ExportablePtr>();
  ASSERT_TRUE((*rec)->write(dir.string(), session.context()).ok());
  auto ds = agrimap::io::open_dataset((dir / "orchard.bag").string());
  ASSERT_TRUE(ds.ok()) << ds.error();
  std::size_t scans = 0;
  for (const auto& st : (*ds)->streams()) scans += st.name == "/scan" ? st.count : 0;
  EXPECT_EQ(scans, 90u);  // (4 m + 2 x 1 m run-up) at 1 m/s, 15 Hz
  agrimap::pipeline::Context ctx;
  auto p = (*ds)->read("/scan", 10, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_NE(p->get<agrimap::LaserScan>(), nullptr);
  EXPECT_EQ(p->get<agrimap::LaserScan>()->size(), 271u);
}

}  // namespace
}  // namespace agrimap::agrisim
