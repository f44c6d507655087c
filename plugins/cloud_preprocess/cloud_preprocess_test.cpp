#include "cloud_preprocess.h"

#include <gtest/gtest.h>

#include "model/cloud.h"
#include "pipeline/session.h"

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

std::size_t execs(const Session& s, const std::string& id) {
  for (const auto& st : s.stats()) {
    if (st.id == id) return st.executions;
  }
  return 0;
}

TEST(CloudPreprocess, TableDeclaresEveryParameterOnceWithItsSteps) {
  auto def = make_pipeline();
  EXPECT_EQ(def->steps.size(), 3u);
  EXPECT_EQ(def->params.size(), param_table()->specs().size());
  for (const auto& p : def->params) {
    EXPECT_FALSE(p.affects.empty()) << p.key;
    EXPECT_FALSE(p.help.empty()) << p.key;
  }
}

TEST(CloudPreprocess, RunsAndRerunsOnlyWhatAParameterAffects) {
  Session s(make_pipeline(), noisy_plane_source());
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

TEST(CloudPreprocess, InconsistentRoiIsRejectedWithItsKey) {
  Session s(make_pipeline(), noisy_plane_source());
  Roi bad;
  bad.min_z = 2, bad.max_z = 1;
  auto issues = s.set_param("roi", bad);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "roi");
  EXPECT_EQ(issues[0].message, "ROI minimum exceeds its maximum");
}

}  // namespace
}  // namespace agrimap::preprocess
