// The `phasecorr` pipeline on bad and unusual input: an empty scan, an all-NaN one, a scan whose
// beam count changes mid-stream and a 681-beam 240 deg scanner (the CCNY bag's URG) run to the
// end, the bad frames reported as rejected registrations instead of integrated.
#include "pipelines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pipeline/session.h"
#include "pipeline/testing/stream_source.h"
#include "test_rows.h"

namespace agrimap::phasecorr {
namespace {

using pipeline::RunState;
using pipeline::Session;

using pipeline::testing::stream_source;
using pipeline::testing::warned;

// 512 px at 0.02 m, as the `refined` preset, to keep the test quick.
pipeline::ParamValues small_images() {
  return {{"image_size", std::int64_t{512}}, {"cell_size", 0.02}, {"crop", std::int64_t{50}}};
}

TEST(PhasecorrPipeline, BadScansAreRejectedWithAWarningAndTheRunEnds) {
  std::vector<LaserScan> scans;
  for (int k = 0; k < 8; ++k) {
    scans.push_back(testing::scan_of_rows({0.04 * k, 0, 0}, {}, 0.1 * k));
  }
  scans[2].ranges.clear();                                                      // empty
  for (auto& r : scans[3].ranges) r = std::numeric_limits<float>::quiet_NaN();  // all NaN
  scans[5] = testing::scan_of_rows({0.2, 0, 0}, {}, 0.5, 270.0, 0.5);           // 541 beams
  Session s(make_phasecorr_pipeline(), stream_source(scans));
  ASSERT_TRUE(s.set_params(small_images()).empty());
  const auto out = s.run();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  EXPECT_TRUE(warned(s, "frame 2: correlation response 0.0000"));
  EXPECT_TRUE(warned(s, "frame 3: correlation response 0.0000"));
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(est, nullptr);
  ASSERT_EQ(est->size(), 8u);
  // 7 steps of 0.04 m; the two rejected frames repeat the motion before them.
  EXPECT_NEAR(est->poses[7].position().x(), 0.28, 0.03);
  EXPECT_NEAR(est->poses[7].position().y(), 0.0, 0.02);
  // The Inspector's pair: the reference (frame 6) beside the current image, both 128 px.
  const auto* ref = s.products().at("reference_translation_image").get<GrayImage>();
  ASSERT_NE(ref, nullptr);
  EXPECT_EQ(ref->width, 128);
  EXPECT_EQ(ref->caption, "reference translation image");
}

TEST(PhasecorrPipeline, A681Beam240DegreeScannerIsTracked) {
  std::vector<LaserScan> scans;
  for (int k = 0; k < 6; ++k) {
    scans.push_back(
        testing::scan_of_rows({0.05 * k, 0, 0.01 * k}, {}, 0.1 * k, 240.0, 240.0 / 680, 5.6));
  }
  Session s(make_phasecorr_pipeline(), stream_source(scans));
  auto values = small_images();
  values["refine"] = std::string("correlative_ceres");
  ASSERT_TRUE(s.set_params(values).empty());
  ASSERT_EQ(s.run().state, RunState::kDone);
  const auto& est = *s.products().at("trajectory").get<Trajectory>();
  ASSERT_EQ(est.size(), 6u);
  EXPECT_NEAR(est.poses[5].position().x(), 0.25, 0.03);
  // 5 turns of 0.57 deg measured on rotation-image rows 1 deg apart: within 1.5 deg.
  EXPECT_NEAR(to_pose2(est.poses[5].T_world_body).yaw, 0.05, 1.5 * M_PI / 180);
}

}  // namespace
}  // namespace agrimap::phasecorr
