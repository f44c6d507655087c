#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "io/dataset.h"
#include "maize_pipeline.h"
#include "maize_sim.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"
#include "test_files.h"

namespace agrimap::agrisim {
namespace {

namespace fs = std::filesystem;
using agrimap::pipeline::Context;

MaizeRunConfig small_field(GrowthStage stage) {
  MaizeRunConfig c;
  c.field.stage = stage;
  c.field.rows = 4;
  c.field.row_length = 6.0;
  c.field.bumps_per_100m2 = 8.0;
  c.field.slope_along = 0.03;
  c.passes = 1;
  c.duration = 1.0;
  c.lidar.range_noise = 0.0;
  c.lidar.tilt = -10.0;
  c.lidar.azimuth_steps = 900;
  return c;
}

TEST(Maize, StagesHaveThePapersMeanHeights) {
  for (auto [stage, h] : {std::pair{GrowthStage::kDay20, 0.40},
                          {GrowthStage::kDay48, 0.73},
                          {GrowthStage::kDay60, 0.82},
                          {GrowthStage::kDay95, 2.12}}) {
    MaizeConfig c;
    c.stage = stage;
    const MaizeField f = build_maize_field(c);
    double sum = 0;
    for (const auto& p : f.plants) sum += p.height;
    EXPECT_NEAR(sum / f.plants.size(), h, 0.02 * h) << growth_days(stage);
  }
  EXPECT_FALSE(parse_growth_stage("30").ok());
  EXPECT_EQ(parse_growth_stage("30").error(),
            "growth stage '30' is not one of 20, 48, 60, 95 (days)");
}

TEST(Maize, RobotPitchesAndRollsWithTheGround) {
  MaizeConfig c;
  c.bumps_per_100m2 = 0;
  c.slope_along = 0.1;
  c.slope_across = -0.05;
  const MaizeField f = build_maize_field(c);
  const Eigen::Isometry3d T = pose_on_terrain(f, {2.0, 0.3, 0.0});
  const Eigen::Vector3d fwd = T.linear().col(0), left = T.linear().col(1);
  EXPECT_NEAR(fwd.z() / fwd.head<2>().norm(), 0.1, 1e-6);      // nose follows the slope
  EXPECT_NEAR(left.z() / left.head<2>().norm(), -0.05, 1e-3);  // and so does the side
  EXPECT_NEAR(T.translation().z(), 0.1 * 2.0 - 0.05 * 0.3, 1e-9);
}

// Every labelled point, taken to the map frame with the true pose at its own firing time,
// lies on the geometry its label names.
TEST(Maize, LabelsAgreeWithGeometry) {
  Context ctx;
  auto run = simulate_maize(small_field(GrowthStage::kDay48), ctx);
  ASSERT_TRUE(run.ok()) << run.error();
  const MaizeField& f = *run->field;
  const auto& clouds = run->recording.bag.clouds.at("/rslidar_points");
  ASSERT_EQ(clouds.size(), 10u);
  std::size_t ground = 0, stalk = 0, leaf = 0;
  double worst_ground = 0, worst_stalk = 0;
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const auto& fr = clouds[k];
    ASSERT_EQ(fr.labels.size(), fr.cloud->size());
    ASSERT_EQ(fr.instances.size(), fr.cloud->size());
    for (std::size_t i = 0; i < fr.cloud->size(); ++i) {
      const auto& p = (*fr.cloud)[i];
      const double t = k * 0.1 + p.time;
      const Eigen::Vector3d q =
          run->base(t) * run->base_to_sensor * p.getVector3fMap().cast<double>();
      const auto cls = static_cast<Cls>(fr.labels[i]);
      const std::uint32_t id = fr.instances[i];
      if (cls == Cls::kGround) {
        ++ground;
        EXPECT_EQ(id, 0u);
        worst_ground = std::max(worst_ground, std::abs(q.z() - f.ground(q.x(), q.y())));
        continue;
      }
      ASSERT_GE(id, 1u);
      ASSERT_LE(id, f.plants.size());
      const MaizePlant& plant = f.plants[id - 1];
      const double d = std::hypot(q.x() - plant.x, q.y() - plant.y);
      if (cls == Cls::kStem) {
        ++stalk;
        // Distance to the stalk's axis segment (Embree's round curves have spherical caps).
        const double z = std::clamp(q.z(), plant.z - 0.05, plant.z + plant.stalk_height);
        const double axis = std::hypot(d, q.z() - z);
        worst_stalk = std::max(worst_stalk, std::abs(axis - plant.stalk_radius));
      } else {
        ASSERT_EQ(cls, Cls::kLeaf);
        ++leaf;
        EXPECT_LT(d, 1.4 * stage_shape(f.config.stage).leaf_length + f.config.wind + 0.06);
        EXPECT_LE(q.z(), plant.z + plant.height + f.config.wind + 0.01);
      }
    }
  }
  // Float rays over up to ~20 m: millimetres.
  EXPECT_LT(worst_ground, 0.005);
  EXPECT_LT(worst_stalk, 0.003);
  EXPECT_GT(ground, 1000u);
  EXPECT_GT(stalk, 100u);
  EXPECT_GT(leaf, 1000u);
}

TEST(Maize, WindMovesLeavesButNotStalks) {
  MaizeConfig c;
  c.rows = 2;
  c.row_length = 2.0;
  const MaizeField f = build_maize_field(c);
  Scene a, b;
  f.leaves_at(0.0, &a);
  f.leaves_at(0.1, &b);
  int leaf_moved = 0, leaf_hits = 0, stalk_hits = 0, stalk_moved = 0;
  // A fan of rays looking down the first row from above.
  for (int i = 0; i < 400; ++i) {
    const Vec3 o(0.005f * i, static_cast<float>(f.row_y[0]) - 0.8f, 1.5f);
    for (float dz : {-0.3f, -0.6f, -1.0f}) {
      const Vec3 d = Vec3(0, 1, dz).normalized();
      auto ha = cast_nearest({&f.fixed, &a}, o, d, 0, 10),
           hb = cast_nearest({&f.fixed, &b}, o, d, 0, 10);
      if (!ha || !hb) continue;
      if (ha->cls == Cls::kLeaf) {
        ++leaf_hits;
        leaf_moved += (hb->cls != Cls::kLeaf || std::abs(ha->t - hb->t) > 1e-4f) ? 1 : 0;
      }
      if (ha->cls == Cls::kStem && hb->cls == Cls::kStem) {
        ++stalk_hits;
        stalk_moved += std::abs(ha->t - hb->t) > 1e-5f ? 1 : 0;
      }
    }
  }
  EXPECT_GT(leaf_hits, 50);
  EXPECT_GT(leaf_moved, leaf_hits / 2);
  EXPECT_GT(stalk_hits, 0);
  EXPECT_EQ(stalk_moved, 0);
}

fs::path simulate(const std::string& name, int seed) {
  agrimap::pipeline::Session s(
      make_maize_pipeline(),
      std::make_shared<agrimap::pipeline::MemoryFrameSource>(
          std::vector<agrimap::pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  EXPECT_TRUE(s.set_params({{"duration", 0.5},
                            {"rows", std::int64_t{4}},
                            {"row_length", 5.0},
                            {"passes", std::int64_t{1}},
                            {"azimuth_steps", std::int64_t{600}},
                            {"seed", std::int64_t{seed}}})
                  .empty());
  EXPECT_EQ(s.run().state, agrimap::pipeline::RunState::kDone);
  const auto* rec = s.products().at("recording").get<agrimap::pipeline::ExportablePtr>();
  const fs::path dir = agrimap::test::scratch_dir("agrisim_maize", name);
  auto files = (*rec)->write(dir.string(), s.context());
  EXPECT_TRUE(files.ok()) << (files.ok() ? "" : files.error());
  return dir;
}

TEST(Maize, SameSeedSameBytes) {
  const fs::path a = simulate("a", 3), b = simulate("b", 3), c = simulate("c", 4);
  using agrimap::test::read_bytes;
  EXPECT_EQ(read_bytes(a / "maize.bag"), read_bytes(b / "maize.bag"));
  EXPECT_EQ(read_bytes(a / "ground_truth.tum"), read_bytes(b / "ground_truth.tum"));
  EXPECT_EQ(read_bytes(a / "scene.json"), read_bytes(b / "scene.json"));
  EXPECT_NE(read_bytes(a / "maize.bag"), read_bytes(c / "maize.bag"));
}

TEST(Maize, LabelsReadBackThroughOurReader) {
  Context ctx;
  MaizeRunConfig c = small_field(GrowthStage::kDay20);
  c.duration = 0.3;
  auto run = simulate_maize(c, ctx);
  ASSERT_TRUE(run.ok()) << run.error();
  const fs::path dir = agrimap::test::scratch_dir("agrisim_maize", "read");
  ASSERT_TRUE(make_exportable(run->recording, agrimap::io::BagCompression::kLz4)
                  ->write(dir.string(), ctx)
                  .ok());
  auto ds = agrimap::io::open_dataset((dir / "maize.bag").string());
  ASSERT_TRUE(ds.ok()) << ds.error();
  const auto& written = run->recording.bag.clouds.at("/rslidar_points");
  for (std::size_t k = 0; k < written.size(); ++k) {
    auto p = (*ds)->read("/rslidar_points", k, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* fr = p->get<agrimap::PointCloudFrame>();
    ASSERT_NE(fr, nullptr);
    EXPECT_TRUE(fr->has_field("label"));
    EXPECT_TRUE(fr->has_field("plant_id"));
    EXPECT_EQ(fr->labels, written[k].labels);
    EXPECT_EQ(fr->instances, written[k].instances);
    ASSERT_EQ(fr->cloud->size(), written[k].cloud->size());
    EXPECT_EQ((*fr->cloud)[7].x, (*written[k].cloud)[7].x);
  }
  auto truth = agrimap::read_tum((dir / "ground_truth.tum").string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  EXPECT_EQ(truth->size(), 4u);  // 0.3 s at 10 Hz, both ends
}

TEST(Maize, DebiansRosbagReadsTheLabelFields) {
  const fs::path dir = simulate("python", 1);
  const std::string cmd =
      "/usr/bin/python3 -c \"import rosbag,sys; b=rosbag.Bag(sys.argv[1]); "
      "m=next(b.read_messages('/rslidar_points'))[1]; "
      "print(b.get_message_count('/rslidar_points'), [(f.name, f.offset, f.datatype) for f in "
      "m.fields][6:], m.point_step)\" " +
      (dir / "maize.bag").string() + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {0};
  const std::size_t n = std::fread(buf, 1, sizeof(buf) - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), "5 [('label', 22, 2), ('plant_id', 23, 6)] 27\n");
}

}  // namespace
}  // namespace agrimap::agrisim
