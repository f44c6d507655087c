#include "io/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/ros1/rosbag_writer.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

// A bag with clouds at 10 Hz and odometry at 50 Hz, both starting at t = 100 s.
std::string make_bag() {
  const fs::path dir = fs::temp_directory_path() / ("agrimap_dataset_" + std::to_string(getpid()));
  fs::create_directories(dir);
  Ros1BagContent c;
  for (int i = 0; i < 5; ++i) {
    PointCloudFrame f;
    f.stamp = 100.0 + 0.1 * i;
    f.frame_id = "lidar";
    auto cloud = std::make_shared<Cloud>();
    PointXYZIRT p{};
    p.x = static_cast<float>(i);
    cloud->push_back(p);
    f.cloud = cloud;
    c.clouds["/points"].push_back(f);
  }
  for (int i = 0; i <= 25; ++i) {
    Odometry o;
    o.stamp = 100.0 + 0.02 * i;
    o.position.x() = i;
    c.odometry["/odom"].push_back(o);
  }
  const std::string path = (dir / "two_streams.bag").string();
  EXPECT_TRUE(write_ros1_bag(path, c).ok());
  return path;
}

pipeline::PipelineDef def(bool windowed) {
  pipeline::PipelineDef d;
  d.id = "t";
  d.inputs = {{"cloud", "PointCloud2"}, {"odom", "Odometry", false, "", windowed, 0.0, 0.1}};
  return d;
}

TEST(Dataset, SecondaryInputGetsTheLatestMessageAtOrBeforeTheFrame) {
  auto ds = open_dataset(make_bag());
  ASSERT_TRUE(ds.ok()) << ds.error();
  auto src = make_frame_source(*ds, def(false));
  ASSERT_TRUE(src.ok()) << src.error();
  ASSERT_EQ((*src)->size(), 5u);
  pipeline::Context ctx;
  auto frame = (*src)->load(2, ctx);  // t = 100.2: odometry sample 10
  ASSERT_TRUE(frame.ok()) << frame.error();
  EXPECT_DOUBLE_EQ(frame->at("odom").get<Odometry>()->position.x(), 10.0);
  EXPECT_FLOAT_EQ(frame->at("cloud").get<PointCloudFrame>()->cloud->points[0].x, 2.f);
}

TEST(Dataset, WindowedInputGetsEveryMessageAroundTheFrame) {
  auto ds = open_dataset(make_bag());
  ASSERT_TRUE(ds.ok()) << ds.error();
  auto src = make_frame_source(*ds, def(true));
  ASSERT_TRUE(src.ok()) << src.error();
  pipeline::Context ctx;
  auto frame = (*src)->load(1, ctx);  // [100.1, 100.2]: samples 5..10
  ASSERT_TRUE(frame.ok()) << frame.error();
  const auto* list = frame->at("odom").get<pipeline::ProductList>();
  ASSERT_NE(list, nullptr);
  ASSERT_EQ(list->items.size(), 6u);
  EXPECT_DOUBLE_EQ(list->items.front().get<Odometry>()->position.x(), 5.0);
  EXPECT_DOUBLE_EQ(list->items.back().get<Odometry>()->position.x(), 10.0);
}

TEST(Dataset, AnInputBoundToAStreamOfAnotherTypeIsAnError) {
  auto ds = open_dataset(make_bag());
  ASSERT_TRUE(ds.ok()) << ds.error();
  auto src = make_frame_source(*ds, def(false), {{"cloud", "/odom"}});
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().find("input 'cloud' needs PointCloud2"), std::string::npos) << src.error();
}

}  // namespace
}  // namespace agrimap::io
