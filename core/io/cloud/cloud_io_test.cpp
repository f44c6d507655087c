#include "io/cloud/cloud_io.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <vector>

#include "io/dataset.h"
#include "test_files.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

std::string shared(const std::string& rel) { return agrimap::test::shared_data(rel); }

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("agrimap_cloud_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(CloudIo, ReadsTheSharedPcdFiles) {
  if (!fs::exists(shared("cloud3d/pcl"))) GTEST_SKIP() << "../shared/data is absent";
  auto turtle = read_cloud_file(shared("cloud3d/pcl/cturtle.pcd"));
  ASSERT_TRUE(turtle.ok()) << turtle.error();
  EXPECT_GT(turtle->cloud->size(), 100000u);  // README: 167k points with intensity
  auto gicp = read_cloud_file(shared("cloud3d/gicp_pair/251370668.pcd"));
  ASSERT_TRUE(gicp.ok()) << gicp.error();
  EXPECT_EQ(gicp->cloud->size(), 69088u);
  EXPECT_TRUE(gicp->has_field("intensity"));
}

TEST(CloudIo, ReadsKittiBin) {
  if (!fs::exists(shared("cloud3d/kitti_ground"))) GTEST_SKIP() << "../shared/data is absent";
  auto f = read_kitti_bin(shared("cloud3d/kitti_ground/000000.bin"));
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->cloud->size() * 16, fs::file_size(shared("cloud3d/kitti_ground/000000.bin")));
}

TEST(CloudIo, WriteThenReadRoundTripsEveryField) {
  PointCloudFrame frame;
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i) {
    PointXYZIRT p;
    p.x = 0.1f * i, p.y = -0.2f * i, p.z = 1.5f, p.intensity = static_cast<float>(i);
    p.ring = static_cast<std::uint16_t>(i % 16), p.time = 0.001f * i;
    cloud->push_back(p);
  }
  frame.cloud = cloud;
  const auto dir = temp_dir();
  for (const char* name : {"rt.pcd", "rt.ply"}) {
    const std::string path = (dir / name).string();
    ASSERT_TRUE(write_cloud_file(path, frame).ok());
    auto back = read_cloud_file(path);
    ASSERT_TRUE(back.ok()) << back.error();
    ASSERT_EQ(back->cloud->size(), 100u);
    EXPECT_FLOAT_EQ(back->cloud->points[42].y, -8.4f);
    EXPECT_EQ(back->cloud->points[42].ring, 10);
    EXPECT_FLOAT_EQ(back->cloud->points[42].time, 0.042f);
  }
}

// Colours: PCD's packed `rgba` field (0x00RRGGBB), kept aligned with the points when a NaN
// point is dropped, and PLY's red green blue properties; none for a cloud without colour.
TEST(CloudIo, ReadsPcdAndPlyColours) {
  const auto dir = temp_dir();
  const std::string pcd = (dir / "rgb.pcd").string(), ply = (dir / "rgb.ply").string();
  std::ofstream(pcd) << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
                        "FIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                        "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                        "0 0 0 16711680\nnan nan nan 65280\n1 2 3 660510\n";
  std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nproperty uchar red\n"
                        "property uchar green\nproperty uchar blue\nend_header\n"
                        "0 0 0 255 0 0\n4 5 6 0 255 0\n1 2 3 10 20 30\n";
  using C = std::array<std::uint8_t, 3>;
  std::size_t dropped = 0;
  auto a = read_cloud_file(pcd, &dropped);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(dropped, 1u);
  ASSERT_TRUE(a->has_rgb());
  EXPECT_EQ(a->rgb, (std::vector<C>{{255, 0, 0}, {10, 20, 30}}));  // 660510 = 0x0A141E
  auto b = read_cloud_file(ply);
  ASSERT_TRUE(b.ok()) << b.error();
  ASSERT_TRUE(b->has_rgb());
  EXPECT_EQ(b->rgb, (std::vector<C>{{255, 0, 0}, {0, 255, 0}, {10, 20, 30}}));
  EXPECT_FLOAT_EQ(b->cloud->points[2].z, 3.f);
  if (fs::exists(shared("cloud3d/pcl"))) {
    auto turtle = read_cloud_file(shared("cloud3d/pcl/cturtle.pcd"));
    ASSERT_TRUE(turtle.ok()) << turtle.error();
    EXPECT_FALSE(turtle->has_rgb());
    EXPECT_TRUE(turtle->rgb.empty());
  }
}

TEST(CloudIo, BadInputGivesAClearErrorAndAFailedWriteKeepsTheOldFile) {
  const auto dir = temp_dir();
  const std::string bad = (dir / "garbage.pcd").string();
  std::ofstream(bad) << "this is not a point cloud\n";
  auto r = read_cloud_file(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("garbage.pcd"), std::string::npos);
  const std::string trunc = (dir / "trunc.bin").string();
  std::ofstream(trunc) << "12345";
  EXPECT_NE(read_kitti_bin(trunc).error().find("multiple of 16"), std::string::npos);
  EXPECT_NE(read_cloud_file((dir / "x.xyz").string()).error().find("no such file"),
            std::string::npos);

  const std::string keep = (dir / "keep.pcd").string();
  std::ofstream(keep) << "old";
  PointCloudFrame none;  // no cloud: the write fails before touching the file
  EXPECT_FALSE(write_cloud_file(keep, none).ok());
  std::ifstream in(keep);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
}

TEST(CloudIo, TruncatedAndEmptyPcdFilesNeverCrash) {
  if (!fs::exists(shared("cloud3d/pcl"))) GTEST_SKIP() << "../shared/data is absent";
  const auto dir = temp_dir();
  // binary (gicp pair) and binary_compressed (PCL test clouds) variants, cut in half
  for (const char* rel :
       {"cloud3d/gicp_pair/251370668.pcd", "cloud3d/pcl/cturtle.pcd", "cloud3d/pcl/milk.pcd"}) {
    const fs::path src = shared(rel);
    const fs::path cut = dir / ("cut_" + src.filename().string());
    fs::copy_file(src, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, fs::file_size(src) / 2);
    auto r = read_cloud_file(cut.string());
    EXPECT_FALSE(r.ok()) << rel;
    if (!r.ok()) {
      EXPECT_NE(r.error().find(cut.filename().string()), std::string::npos);
    }
  }
  PointCloudFrame empty;
  empty.cloud = std::make_shared<Cloud>();
  const std::string path = (dir / "empty.pcd").string();
  ASSERT_TRUE(write_cloud_file(path, empty).ok());
  auto back = read_cloud_file(path);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_TRUE(back->cloud->empty());
}

TEST(Dataset, OpensAPcdAsOneCloudStream) {
  if (!fs::exists(shared("cloud3d/pcl"))) GTEST_SKIP() << "../shared/data is absent";
  auto ds = open_dataset(shared("cloud3d/pcl/bun0.pcd"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  ASSERT_EQ((*ds)->streams().size(), 1u);
  EXPECT_EQ((*ds)->streams()[0].type, "PointCloud2");
  pipeline::Context ctx;
  auto p = (*ds)->read("cloud", 0, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_NE(p->get<PointCloudFrame>(), nullptr);
  EXPECT_GT(p->get<PointCloudFrame>()->cloud->size(), 0u);
  EXPECT_FALSE(open_dataset("/nonexistent.pcd").ok());
  EXPECT_NE(open_dataset(shared("README.md")).error().find("unsupported file type"),
            std::string::npos);
}

}  // namespace
}  // namespace agrimap::io
