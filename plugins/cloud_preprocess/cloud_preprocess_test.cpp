#include "cloud_preprocess.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/cloud.h"
#include "pipeline/session.h"
#include "pipeline/testing/param_rerun_check.h"

namespace agrimap::preprocess {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;
using pipeline::RunState;
using pipeline::Session;

std::shared_ptr<MemoryFrameSource> noisy_plane_source() {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      PointXYZIRT p{};
      p.x = 0.02f * i, p.y = 0.02f * j, p.z = 0.001f * static_cast<float>((i * 7 + j * 3) % 5);
      cloud->push_back(p);
    }
  PointXYZIRT spike{};
  spike.x = 1, spike.y = 1, spike.z = 5;  // outlier
  cloud->push_back(spike);
  PointCloudFrame f;
  f.cloud = cloud;
  return std::make_shared<MemoryFrameSource>(
      std::vector<MemoryFrameSource::Frame>{{0.0, {{"cloud", Product::make(f, 0)}}}});
}

// A 20 x 20 plane at 0.1 m spacing from (0.05, 0.05) whose 0.2 m voxels hold 2 x 2 points,
// coloured so that voxel (u, v) averages to (10 u, 10 v + 1, 7); plus a point outside the ROI
// x <= 1 m and a spike above the plane, each in a colour of its own.
std::shared_ptr<MemoryFrameSource> coloured_plane_source() {
  auto cloud = std::make_shared<Cloud>();
  PointCloudFrame f;
  auto add = [&](float x, float y, float z, std::array<std::uint8_t, 3> rgb) {
    PointXYZIRT p{};
    p.x = x, p.y = y, p.z = z;
    cloud->push_back(p);
    f.rgb.push_back(rgb);
    f.instances.push_back(7);
  };
  add(1.55f, 0.55f, 0.0f, {1, 2, 3});      // outside the ROI
  add(0.55f, 0.55f, 5.0f, {255, 0, 255});  // outlier
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      add(0.05f + 0.1f * i, 0.05f + 0.1f * j, 0.0f,
          {static_cast<std::uint8_t>(10 * (i / 2) + i % 2),
           static_cast<std::uint8_t>(10 * (j / 2) + 2 * (j % 2)), 7});
    }
  f.cloud = cloud;
  return std::make_shared<MemoryFrameSource>(
      std::vector<MemoryFrameSource::Frame>{{0.0, {{"cloud", Product::make(f, 0)}}}});
}

std::size_t execs(const Session& s, const std::string& id) {
  for (const auto& st : s.stats()) {
    if (st.id == id) return st.executions;
  }
  return 0;
}

TEST(CloudPreprocess, TableDeclaresEveryParameterOnceWithItsSteps) {
  auto def = make_pipeline();
  EXPECT_EQ(def->steps.size(), 4u);
  EXPECT_EQ(def->params.size(), param_table()->specs().size());
  for (const auto& p : def->params) {
    EXPECT_FALSE(p.affects.empty()) << p.key;
    EXPECT_FALSE(p.help.empty()) << p.key;
  }
}

// What the tests below enable: every stage is off by default (DefaultsKeepTheWholeCloud).
const pipeline::ParamValues kAllOn = {
    {"crop_enabled", true}, {"voxel_size", 0.05}, {"outliers_enabled", true}};

TEST(CloudPreprocess, DefaultsKeepTheWholeCloud) {
  Session s(make_pipeline(), noisy_plane_source());
  ASSERT_EQ(s.run().state, RunState::kDone);
  EXPECT_EQ(s.products().at("filtered").get<PointCloudFrame>()->cloud->size(), 10001u);
}

TEST(CloudPreprocess, EveryParameterRerunsExactlyItsStepAndWhatFollows) {
  for (const auto& m :
       pipeline::testing::param_rerun_mismatches(make_pipeline(), noisy_plane_source, kAllOn)) {
    ADD_FAILURE() << m;
  }
}

TEST(CloudPreprocess, RunsAndRerunsOnlyWhatAParameterAffects) {
  Session s(make_pipeline(), noisy_plane_source());
  ASSERT_TRUE(s.set_params(kAllOn).empty());
  ASSERT_EQ(s.run().state, RunState::kDone);
  const auto* out = s.products().at("filtered").get<PointCloudFrame>();
  ASSERT_NE(out, nullptr);
  // 2 m x 2 m at 0.05 m voxels: 40 x 40 = 1600 cells (+-1 row at the far edge).
  EXPECT_GE(out->cloud->size(), 1500u);
  EXPECT_LE(out->cloud->size(), 1700u);
  for (const auto& p : out->cloud->points) EXPECT_LT(p.z, 1.0f) << "the spike survived";

  ASSERT_TRUE(s.set_param("voxel_size", 0.1).empty());
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "crop"), 1u);
  EXPECT_EQ(execs(s, "voxel"), 2u);
  EXPECT_EQ(execs(s, "outliers"), 2u);
  EXPECT_LE(s.products().at("filtered").get<PointCloudFrame>()->cloud->size(), 450u);

  Roi band;
  band.max_x = 1.0;
  ASSERT_TRUE(s.set_param("roi", band).empty());
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "crop"), 2u);
  for (const auto& p : s.products().at("filtered").get<PointCloudFrame>()->cloud->points) {
    EXPECT_LE(p.x, 1.0f);
  }
}

TEST(CloudPreprocess, EveryStepKeepsTheColourOfEachSurvivingPoint) {
  Session s(make_pipeline(), coloured_plane_source());
  ASSERT_TRUE(s.set_params(kAllOn).empty());
  Roi roi;
  roi.max_x = 1.0;
  ASSERT_TRUE(s.set_param("roi", roi).empty());
  ASSERT_TRUE(s.set_param("voxel_size", 0.2).empty());
  ASSERT_EQ(s.run().state, RunState::kDone);
  const auto* cropped = s.products().at("cropped").get<PointCloudFrame>();
  ASSERT_NE(cropped, nullptr);
  ASSERT_EQ(cropped->cloud->size(), 201u);  // the spike and 10 x 20 plane points
  ASSERT_TRUE(cropped->has_rgb()) << "the crop lost the colour";
  EXPECT_EQ(cropped->rgb[0], (std::array<std::uint8_t, 3>{255, 0, 255}));
  EXPECT_EQ(cropped->instances.size(), 201u);
  const auto* out = s.products().at("filtered").get<PointCloudFrame>();
  ASSERT_NE(out, nullptr);
  EXPECT_GE(out->cloud->size(), 45u);  // 5 x 10 voxels, minus at most a few edge outliers
  EXPECT_LE(out->cloud->size(), 50u);
  ASSERT_TRUE(out->has_rgb()) << "voxel or outlier step lost the colour";
  EXPECT_TRUE(out->instances.empty()) << "voxel centroids have no plant id";
  for (std::size_t i = 0; i < out->cloud->size(); ++i) {
    const auto& p = (*out->cloud)[i];
    ASSERT_LT(p.z, 1.0f) << "the spike survived";
    const long u = std::lround((p.x - 0.1) / 0.2), v = std::lround((p.y - 0.1) / 0.2);
    EXPECT_EQ(out->rgb[i], (std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(10 * u),
                                                        static_cast<std::uint8_t>(10 * v + 1), 7}))
        << p.x << " " << p.y;
  }
}

TEST(CloudPreprocess, InconsistentRoiIsRejectedWithItsKey) {
  Session s(make_pipeline(), noisy_plane_source());
  Roi bad;
  bad.min_z = 2, bad.max_z = 1;
  auto issues = s.set_param("roi", bad);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "roi");
  EXPECT_EQ(issues[0].message, "ROI minimum exceeds its maximum");
}

TEST(CloudPreprocess, AClassListThatIsNoneIsRejectedWithItsKey) {
  Session s(make_pipeline(), noisy_plane_source());
  auto issues = s.set_param("drop_classes", std::string("7,noise"));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "drop_classes");
  EXPECT_EQ(issues[0].message, "'noise' is not a class code 0-255 or a range of them such as 3-5");
  EXPECT_TRUE(s.set_param("drop_classes", std::string("7, 18")).empty());
}

}  // namespace
}  // namespace agrimap::preprocess
