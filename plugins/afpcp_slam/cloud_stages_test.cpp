#include "cloud_stages.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::afpcp {
namespace {

PointXYZIRT point(double x, double y, double z, float intensity, int ring) {
  PointXYZIRT p{};
  p.x = static_cast<float>(x), p.y = static_cast<float>(y), p.z = static_cast<float>(z);
  p.intensity = intensity;
  p.ring = static_cast<std::uint16_t>(ring);
  return p;
}

TEST(Projection, KeepsTheMinimumHorizontalRangePerBinOverAllRings) {
  Cloud c;
  const double bearing = 0.5;  // [rad]
  // Three rings at one bearing: ranges 4, 2.5, 3 (the middle one nearest).
  c.push_back(point(4 * std::cos(bearing), 4 * std::sin(bearing), -0.5, 10, 0));
  c.push_back(point(2.5 * std::cos(bearing), 2.5 * std::sin(bearing), 0.7, 20, 5));
  c.push_back(point(3 * std::cos(bearing), 3 * std::sin(bearing), 0.1, 30, 9));
  c.push_back(point(-1.0, 0.0, 0.0, 40, 3));  // bearing pi: the first/last bin
  const LaserScan s = project_to_scan(c, 1800, 0.2, 15.0, 1.0, "base_link");
  ASSERT_EQ(s.size(), 1800u);
  EXPECT_NEAR(s.angle_increment, 2 * M_PI / 1800, 1e-12);  // r of formula 4
  const auto bin = static_cast<std::size_t>(std::lround((bearing + M_PI) / s.angle_increment));
  EXPECT_NEAR(s.ranges[bin], 2.5, 1e-5);
  EXPECT_FLOAT_EQ(s.intensities[bin], 20.0f);
  EXPECT_NEAR(s.angle(bin), bearing, s.angle_increment / 2);
  EXPECT_NEAR(s.ranges[0], 1.0, 1e-5);
  std::size_t finite = 0;
  for (float r : s.ranges) finite += std::isfinite(r) ? 1 : 0;
  EXPECT_EQ(finite, 2u) << "empty bins are +inf (no return)";
}

TEST(Roi, HeightBandIsInTheFloorFrameAndRangesAreHorizontal) {
  Cloud c;
  c.push_back(point(2, 0, -0.5, 1, 0));   // z_base 0.25: below the band
  c.push_back(point(2, 0, 0.0, 1, 1));    // 0.75: kept
  c.push_back(point(2, 0, 0.9, 1, 2));    // 1.65: above
  c.push_back(point(0.1, 0, 0.0, 1, 3));  // too close
  c.push_back(point(20, 0, 0.0, 1, 4));   // too far
  RoiOptions o;
  RoiResult r = apply_roi(c, o);
  ASSERT_EQ(r.cloud.size(), 1u);
  EXPECT_NEAR(r.cloud.points[0].z, 0.75, 1e-6);
  o.height_filter = false;
  EXPECT_EQ(apply_roi(c, o).cloud.size(), 3u);
}

TEST(Roi, HorizontalSliceKeepsTheRingNearestZeroElevation) {
  Cloud c;
  for (int ring = 0; ring < 16; ++ring) {
    const double elev = (-15.0 + 2.0 * ring) * M_PI / 180.0;
    for (int k = 0; k < 10; ++k) {
      const double a = k * 0.6;
      c.push_back(point(5 * std::cos(a), 5 * std::sin(a), 5 * std::tan(elev), 1, ring));
    }
  }
  RoiOptions o;
  o.height_filter = false;
  o.rings = RingSelection::kHorizontal;
  RoiResult r = apply_roi(c, o);
  EXPECT_TRUE(r.ring == 7 || r.ring == 8) << r.ring;  // -1 or +1 deg
  EXPECT_EQ(r.cloud.size(), 10u);
  for (const auto& p : r.cloud.points) EXPECT_EQ(p.ring, r.ring);
}

}  // namespace
}  // namespace agrimap::afpcp
