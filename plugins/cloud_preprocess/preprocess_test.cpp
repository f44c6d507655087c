#include "preprocess.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <memory>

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

TEST(Preprocess, VoxelGridTilesACloudWhoseVoxelsOverflowPclsIndex) {
  // A 1 km x 1 km x 100 m aerial tile at 5 cm is 8e11 voxels, past PCL's int32 index: PCL
  // would return the input unchanged. Clusters of 3 points inside one voxel every 50 m, plus
  // a voxel-aligned pair at a tile border candidate, must each become their mean.
  Cloud c;
  auto add = [&c](float x, float y, float z) {
    PointXYZIRT p{};
    p.x = x, p.y = y, p.z = z;
    c.push_back(p);
  };
  std::size_t clusters = 0;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j, ++clusters) {
      const float x = 50.0f * i + 0.0125f, y = 50.0f * j + 0.0125f, z = 5.0f * ((i + j) % 20);
      add(x, y, z + 0.0125f), add(x + 0.02f, y, z + 0.0125f), add(x, y + 0.02f, z + 0.0325f);
    }
  auto out = voxel_downsample(c, 0.05);
  ASSERT_TRUE(out.ok()) << out.error();
  ASSERT_EQ(out->size(), clusters);
  for (const auto& p : out->points) {
    const float dx = std::fmod(p.x, 50.0f), dy = std::fmod(p.y, 50.0f);
    EXPECT_NEAR(dx, 0.0125f + 0.02f / 3, 1e-3) << p.x;
    EXPECT_NEAR(dy, 0.0125f + 0.02f / 3, 1e-3) << p.y;
  }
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

using Rgb = std::array<std::uint8_t, 3>;

// The lattice as a frame whose colour, label and instance encode each point's lattice index,
// so that any point can be checked against the colour it started with.
Rgb colour_of(const PointXYZIRT& p) {
  const auto cell = [](float v) {
    return static_cast<std::uint8_t>(std::lround((v - 0.05f) * 10));
  };
  return {cell(p.x), static_cast<std::uint8_t>(100 + cell(p.y)),
          static_cast<std::uint8_t>(200 + cell(p.z))};
}
PointCloudFrame coloured_lattice() {
  PointCloudFrame f;
  auto c = std::make_shared<Cloud>(lattice());
  for (const auto& p : c->points) {
    f.rgb.push_back(colour_of(p));
    f.labels.push_back(colour_of(p)[0]);
    f.instances.push_back(1000u + colour_of(p)[1]);
  }
  f.cloud = c;
  return f;
}

TEST(Preprocess, CropKeepsEachSurvivorsColourLabelAndInstance) {
  Roi roi;
  roi.min_x = 0.3, roi.max_y = 0.5, roi.range_max = 1.0;
  const PointCloudFrame in = coloured_lattice();
  const PointCloudFrame out = subset_points(in, crop_indices(*in.cloud, roi));
  EXPECT_EQ(out.cloud->size(), crop_roi(*in.cloud, roi).size());
  ASSERT_TRUE(out.has_rgb());
  ASSERT_EQ(out.labels.size(), out.cloud->size());
  ASSERT_EQ(out.instances.size(), out.cloud->size());
  for (std::size_t i = 0; i < out.cloud->size(); ++i) {
    const auto& p = (*out.cloud)[i];
    EXPECT_EQ(out.rgb[i], colour_of(p)) << i;
    EXPECT_EQ(out.labels[i], colour_of(p)[0]) << i;
    EXPECT_EQ(out.instances[i], 1000u + colour_of(p)[1]) << i;
  }
}

TEST(Preprocess, SelectionFollowsTheIndexOrderAndClearsMismatchedVectors) {
  PointCloudFrame in = coloured_lattice();
  in.labels.pop_back();  // stale: one entry short
  const PointCloudFrame out = subset_points(in, {999, 0, 555});
  ASSERT_EQ(out.cloud->size(), 3u);
  EXPECT_EQ(out.rgb, (std::vector<Rgb>{{9, 109, 209}, {0, 100, 200}, {5, 105, 205}}));
  EXPECT_EQ(out.instances, (std::vector<std::uint32_t>{1109, 1100, 1105}));
  EXPECT_TRUE(out.labels.empty()) << "a vector that did not match the cloud must be cleared";
}

TEST(Preprocess, VoxelGridGivesEachCentroidTheMeanColourOfItsVoxel) {
  PointCloudFrame in = coloured_lattice();
  // 2 x 2 x 2 points per voxel; blue gets +0..+7 inside a voxel so its mean is +3.5 -> 3.
  for (std::size_t i = 0; i < in.cloud->size(); ++i) {
    const auto& p = (*in.cloud)[i];
    const int z = colour_of(p)[2] - 200;
    const int bit = (colour_of(p)[0] % 2) + 2 * (colour_of(p)[1] % 2) + 4 * (z % 2);
    in.rgb[i][2] = static_cast<std::uint8_t>(10 * (z / 2) + bit);
  }
  in.labels[1] = 1;  // point (0, 0, 1) votes 1: voxel (0, 0, 0) has five votes for 1
  auto out = voxel_downsample(in, 0.2);
  ASSERT_TRUE(out.ok()) << out.error();
  ASSERT_EQ(out->cloud->size(), 125u);
  ASSERT_TRUE(out->has_rgb());
  ASSERT_EQ(out->labels.size(), 125u);
  EXPECT_TRUE(out->instances.empty()) << "a centroid belongs to no single plant";
  for (std::size_t i = 0; i < out->cloud->size(); ++i) {
    const auto& p = (*out->cloud)[i];
    // Centroids at 0.1, 0.3, ...: voxel index v holds lattice cells 2v and 2v + 1.
    const auto v = [](float c) { return static_cast<int>(std::lround((c - 0.1f) / 0.2f)); };
    // Mean of cells 2v and 2v + 1 is 2v + 0.5, rounded down by PCL to 2v.
    const Rgb expected{static_cast<std::uint8_t>(2 * v(p.x)),
                       static_cast<std::uint8_t>(100 + 2 * v(p.y)),
                       static_cast<std::uint8_t>(10 * v(p.z) + 3)};
    EXPECT_EQ(out->rgb[i], expected) << p.x << " " << p.y << " " << p.z;
    const int label = v(p.x) == 0 && v(p.y) == 0 && v(p.z) == 0 ? 1 : 2 * v(p.x);
    EXPECT_EQ(out->labels[i], label) << "majority, ties to the smaller label";
  }
  // Without colour or labels the frame path matches the plain cloud path.
  PointCloudFrame plain;
  plain.cloud = in.cloud;
  plain.rgb.resize(3);  // stale
  auto bare = voxel_downsample(plain, 0.2);
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(bare->cloud->size(), 125u);
  EXPECT_TRUE(bare->rgb.empty());
}

TEST(Preprocess, EachCentroidTakesTheRecordOfTheFirstPointOfItsVoxel) {
  PointCloudFrame in = coloured_lattice();
  auto records = std::make_shared<PointRecords>();
  records->format = "test";
  records->stride = 4;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    const auto* b = reinterpret_cast<const std::uint8_t*>(&i);
    records->bytes.insert(records->bytes.end(), b, b + 4);
  }
  in.records = records;
  auto out = voxel_downsample(in, 0.2);
  ASSERT_TRUE(out.ok()) << out.error();
  ASSERT_TRUE(out->has_records()) << "centroids lost the source records";
  ASSERT_EQ(out->records->count(), 125u);
  for (std::size_t i = 0; i < 125; ++i) {
    const auto& p = (*out->cloud)[i];
    const auto v = [](float c) { return static_cast<int>(std::lround((c - 0.1f) / 0.2f)); };
    std::uint32_t index = 0;
    std::memcpy(&index, out->records->record(i), 4);
    // Lattice point (i, j, k) has index 100 i + 10 j + k; voxel (u, v, w) starts at 2u, 2v, 2w.
    EXPECT_EQ(index, static_cast<std::uint32_t>(200 * v(p.x) + 20 * v(p.y) + 2 * v(p.z))) << i;
  }
}

TEST(Preprocess, OutlierRemovalDropsTheOutliersColourWithIt) {
  PointCloudFrame in = coloured_lattice();
  auto c = std::make_shared<Cloud>(*in.cloud);
  PointXYZIRT far{};
  far.x = 50, far.y = 50, far.z = 50;
  c->push_back(far);
  in.cloud = c;
  in.rgb.push_back({255, 0, 255});
  in.labels.push_back(250);
  in.instances.push_back(9);
  const PointCloudFrame out = subset_points(in, outlier_inliers(*c, 8, 1.0));
  ASSERT_LT(out.cloud->size(), c->size());
  ASSERT_TRUE(out.has_rgb());
  ASSERT_EQ(out.labels.size(), out.cloud->size());
  for (std::size_t i = 0; i < out.cloud->size(); ++i) {
    ASSERT_LT((*out.cloud)[i].x, 2.0f) << "the isolated point survived";
    EXPECT_EQ(out.rgb[i], colour_of((*out.cloud)[i])) << i;
    EXPECT_NE(out.instances[i], 9u);
  }
}

TEST(Preprocess, ClassListsTakeCodesAndRangesAndNameWhatIsWrong) {
  EXPECT_EQ(*parse_classes("18, 7"), (std::vector<std::uint8_t>{7, 18}));
  EXPECT_EQ(*parse_classes("3-5,4"), (std::vector<std::uint8_t>{3, 4, 5}));
  EXPECT_EQ(*parse_classes(" 0 , 255 ,"), (std::vector<std::uint8_t>{0, 255}));
  EXPECT_TRUE(parse_classes("")->empty());
  for (const char* bad : {"x", "300", "5-3", "1-2-3", "7.5", "-4"}) {
    auto r = parse_classes(std::string("2,") + bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error(), std::string("'") + bad +
                             "' is not a class code 0-255 or a range of them such as 3-5");
  }
  EXPECT_EQ(class_kept({2, 7, 5, 7, 18}, {7, 18}), (pcl::Indices{0, 2}));
}

}  // namespace
}  // namespace agrimap::preprocess
