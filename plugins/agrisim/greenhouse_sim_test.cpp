#include "greenhouse_sim.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "greenhouse_pipeline.h"
#include "io/dataset.h"
#include "model/cloud.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"
#include "test_files.h"

namespace agrimap::agrisim {
namespace {

namespace fs = std::filesystem;
using agrimap::pipeline::Context;

fs::path scratch(const std::string& name) { return agrimap::test::scratch_dir("agrisim", name); }

std::string slurp(const fs::path& p) { return agrimap::test::read_bytes(p); }

// Runs the pipeline for `duration` seconds of driving and writes the recording.
fs::path simulate(const std::string& name, double duration, int seed) {
  agrimap::pipeline::Session s(
      make_greenhouse_pipeline(),
      std::make_shared<agrimap::pipeline::MemoryFrameSource>(
          std::vector<agrimap::pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  EXPECT_TRUE(s.set_params({{"duration", duration}, {"seed", std::int64_t{seed}}}).empty());
  EXPECT_EQ(s.run().state, agrimap::pipeline::RunState::kDone);
  const auto* rec = s.products().at("recording").get<agrimap::pipeline::ExportablePtr>();
  const fs::path dir = scratch(name);
  auto files = (*rec)->write(dir.string(), s.context());
  EXPECT_TRUE(files.ok()) << (files.ok() ? "" : files.error());
  return dir;
}

TEST(GreenhouseSim, RecordingReadsBackThroughOurReader) {
  const fs::path dir = simulate("read", 2.0, 1);
  auto ds = agrimap::io::open_dataset((dir / "greenhouse.bag").string());
  ASSERT_TRUE(ds.ok()) << ds.error();
  std::size_t clouds = 0, odom = 0;
  for (const auto& st : (*ds)->streams()) {
    if (st.name == "/rslidar_points") clouds = st.count;
    if (st.name == "/odom") odom = st.count;
  }
  EXPECT_EQ(clouds, 20u);  // 2 s at 10 Hz
  EXPECT_EQ(odom, 101u);   // 50 Hz, both ends
  Context ctx;
  auto p = (*ds)->read("/rslidar_points", 3, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  const auto* f = p->get<agrimap::PointCloudFrame>();
  ASSERT_NE(f, nullptr);
  EXPECT_GT(f->cloud->size(), 10000u);
  for (const char* field : {"x", "y", "z", "intensity", "ring", "time"}) {
    EXPECT_TRUE(f->has_field(field)) << field;
  }
  float max_time = 0;
  for (const auto& pt : f->cloud->points) max_time = std::max(max_time, pt.time);
  EXPECT_GT(max_time, 0.09f);  // per-point times span the 0.1 s sweep
  EXPECT_LT(max_time, 0.1f);
  auto truth = agrimap::read_tum((dir / "ground_truth.tum").string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  EXPECT_EQ(truth->size(), 101u);
}

TEST(GreenhouseSim, DebiansRosbagReadsTheRecording) {
  const fs::path dir = simulate("python", 1.0, 1);
  const std::string cmd =
      "/usr/bin/python3 -c \"import rosbag,sys; b=rosbag.Bag(sys.argv[1]); "
      "print(b.get_message_count('/rslidar_points'), b.get_message_count('/odom'), "
      "b.get_message_count('/tf_static'))\" " +
      (dir / "greenhouse.bag").string() + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {0};
  const std::size_t n = std::fread(buf, 1, sizeof(buf) - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), "10 51 1\n");
}

TEST(GreenhouseSim, SameSeedSameBytes) {
  const fs::path a = simulate("a", 1.0, 7), b = simulate("b", 1.0, 7), c = simulate("c", 1.0, 8);
  EXPECT_EQ(slurp(a / "greenhouse.bag"), slurp(b / "greenhouse.bag"));
  EXPECT_EQ(slurp(a / "ground_truth.tum"), slurp(b / "ground_truth.tum"));
  EXPECT_NE(slurp(a / "greenhouse.bag"), slurp(c / "greenhouse.bag"));
}

TEST(GreenhouseSim, MotionDistortsTheSweep) {
  // A wall 3 m ahead; the sensor drives towards it at 0.6 m/s. The last firings of a sweep
  // (azimuth just below 360 deg, 0.1 s after the first) see the wall 6 cm closer than a
  // static sensor does.
  Scene wall;
  wall.add_box({3, -10, -1}, {3.1f, 10, 3}, Cls::kWall, 1);
  wall.commit();
  LidarConfig lidar;
  lidar.range_noise = 0.0;
  auto at = [](double v) {
    return [v](double t) {
      Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
      T.translation() = Eigen::Vector3f(static_cast<float>(v * t), 0, 1);
      return T;
    };
  };
  std::mt19937_64 rng(1);
  const agrimap::Cloud moving = sweep(wall, lidar, at(0.6), 0.0, rng);
  const agrimap::Cloud still = sweep(wall, lidar, at(0.0), 0.0, rng);
  auto last_forward = [](const agrimap::Cloud& c) {
    float x = 0;
    for (const auto& p : c.points) {
      if (p.ring == 7 && p.y < 0 && p.y > -0.05f) x = p.x;  // azimuth just below 360 deg
    }
    return x;
  };
  EXPECT_NEAR(last_forward(still) - last_forward(moving), 0.6 * 0.1, 0.003);
}

}  // namespace
}  // namespace agrimap::agrisim
