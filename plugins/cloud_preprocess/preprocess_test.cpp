#include "preprocess.h"

#include <gtest/gtest.h>

namespace agrimap::preprocess {
namespace {

// A 10 x 10 x 10 lattice with 0.1 m spacing from (0.05, 0.05, 0.05): 1000 points.
Cloud lattice() {
  Cloud c;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        PointXYZIRT p{};
        p.x = 0.05f + 0.1f * i, p.y = 0.05f + 0.1f * j, p.z = 0.05f + 0.1f * k;
        c.push_back(p);
      }
  return c;
}

TEST(Preprocess, CropKeepsExactlyThePointsInsideBoxAndRange) {
  Roi roi;
  roi.min_z = 0.0, roi.max_z = 0.5;  // 5 of 10 layers
  EXPECT_EQ(crop_roi(lattice(), roi).size(), 500u);
  roi.range_max = 0.3;  // horizontal radius 0.3 m around the origin
  std::size_t expected = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      expected += std::hypot(x, y) <= 0.3 ? 5 : 0;
    }
  EXPECT_EQ(crop_roi(lattice(), roi).size(), expected);
}

TEST(Preprocess, VoxelGridMergesEachCellToItsCentroid) {
  auto out = voxel_downsample(lattice(), 0.2);  // 2 x 2 x 2 lattice points per voxel
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(out->size(), 125u);
  for (const auto& p : out->points) {
    // centroids of 0.05/0.15, 0.25/0.35 ... are at 0.1, 0.3, ...
    const double cells = (p.x - 0.1) / 0.2;
    EXPECT_NEAR(cells, std::round(cells), 1e-4) << p.x;
  }
  EXPECT_EQ(voxel_downsample(lattice(), 0.0)->size(), 1000u);  // disabled
}

TEST(Preprocess, VoxelGridRefusesOverflowInsteadOfReturningTheInput) {
  Cloud c = lattice();
  PointXYZIRT far{};
  far.x = 1e5f, far.y = 1e5f, far.z = 1e3f;
  c.push_back(far);
  auto out = voxel_downsample(c, 0.001);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().find("too small"), std::string::npos);
}

TEST(Preprocess, OutlierRemovalDropsAnIsolatedPoint) {
  Cloud c = lattice();
  PointXYZIRT far{};
  far.x = 50, far.y = 50, far.z = 50;
  c.push_back(far);
  Cloud out = remove_outliers(c, 8, 1.0);
  EXPECT_LT(out.size(), c.size());
  for (const auto& p : out.points) EXPECT_LT(p.x, 2.0f);
}

}  // namespace
}  // namespace agrimap::preprocess
