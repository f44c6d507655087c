// write_ply_binary gives PCL's PLYWriter::writeBinary bytes, with and without colour, for NaN
// points, a sensor pose and an organised cloud; and write_cloud_file's .ply goes through it.
#include "io/cloud/ply_writer.h"

#include <gtest/gtest.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/cloud/cloud_io.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 6 points (one NaN) as a 3 x 2 organised cloud seen from a turned sensor.
PointCloudFrame frame(bool rgb) {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 6; ++i) {
    PointXYZIRT p;
    p.x = 1.5f * static_cast<float>(i), p.y = -2.25f, p.z = i == 3 ? NAN : 0.125f * i;
    p.intensity = 7.0f + static_cast<float>(i), p.ring = static_cast<std::uint16_t>(i * 300);
    p.time = 0.01f * static_cast<float>(i);
    cloud->push_back(p);
  }
  cloud->width = 3, cloud->height = 2;
  cloud->sensor_origin_ = {1.0f, 2.0f, 3.0f, 0.0f};
  cloud->sensor_orientation_ =
      Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
  PointCloudFrame f;
  f.cloud = cloud;
  f.fields = {"x", "y", "z", "intensity", "ring", "time"};
  for (int i = 0; rgb && i < 6; ++i) {
    f.rgb.push_back({static_cast<std::uint8_t>(40 * i), 200, static_cast<std::uint8_t>(255 - i)});
  }
  return f;
}

// What PCL writes for `f` (the rgba field concatenated to the points, as cloud_io did).
std::string pcl_bytes(const PointCloudFrame& f, const fs::path& path) {
  pcl::PCLPointCloud2 points, out;
  pcl::toPCLPointCloud2(*f.cloud, points);
  out = points;
  if (f.has_rgb()) {
    pcl::PointCloud<pcl::RGB> colours(f.cloud->width, f.cloud->height);
    for (std::size_t i = 0; i < colours.size(); ++i) {
      colours[i].r = f.rgb[i][0], colours[i].g = f.rgb[i][1], colours[i].b = f.rgb[i][2];
      colours[i].a = 255;
    }
    pcl::PCLPointCloud2 rgb;
    pcl::toPCLPointCloud2(colours, rgb);
    EXPECT_TRUE(pcl::concatenateFields(points, rgb, out));
  }
  EXPECT_EQ(pcl::PLYWriter().writeBinary(path.string(), out, f.cloud->sensor_origin_,
                                         f.cloud->sensor_orientation_),
            0);
  return bytes(path);
}

class PlyWriterTest : public ::testing::TestWithParam<bool> {};

TEST_P(PlyWriterTest, GivesPclsBytes) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("agrimap_ply_writer_test_" + std::to_string(::getpid()) + (GetParam() ? "_rgb" : ""));
  fs::create_directories(dir);
  const PointCloudFrame f = frame(GetParam());
  const std::string expected = pcl_bytes(f, dir / "pcl.ply");
  ASSERT_TRUE(write_ply_binary((dir / "ours.ply").string(), f).ok());
  const std::string ours = bytes(dir / "ours.ply");
  EXPECT_EQ(ours.size(), expected.size());
  EXPECT_TRUE(ours == expected) << "the PLY bytes differ from PCL's";
  // write_cloud_file's .ply is this writer, and our reader takes the file back.
  ASSERT_TRUE(write_cloud_file((dir / "cloud.ply").string(), f).ok());
  EXPECT_TRUE(bytes(dir / "cloud.ply") == expected);
  auto back = read_cloud_file((dir / "cloud.ply").string());
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->cloud->size(), 5u);  // the reader drops the NaN point
  EXPECT_FLOAT_EQ(back->cloud->points[4].x, 7.5f);
  EXPECT_EQ(back->cloud->points[3].ring, 1200);
  EXPECT_EQ(back->has_rgb(), GetParam());
  if (GetParam()) {
    EXPECT_EQ(back->rgb[2][0], 80);
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Colour, PlyWriterTest, ::testing::Bool());

}  // namespace
}  // namespace agrimap::io
