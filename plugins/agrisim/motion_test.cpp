#include "motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::agrisim {
namespace {

TEST(Motion, BoustrophedonIsContinuousAndVisitsEveryAisle) {
  const std::vector<double> aisles{-1.8, -0.6, 0.6, 1.8};
  const Path p = Path::boustrophedon(aisles, -0.5, 4.5);
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(p.length(), 4 * 5.0 + 3 * pi * 0.6, 1e-9);
  Pose2 prev = p.at(0);
  for (double s = 0.01; s <= p.length(); s += 0.01) {
    const Pose2 q = p.at(s);
    EXPECT_LT(std::hypot(q.x - prev.x, q.y - prev.y), 0.0101) << "jump at s = " << s;
    prev = q;
  }
  EXPECT_NEAR(p.at(p.length()).x, -0.5, 1e-9);
  EXPECT_NEAR(p.at(p.length()).y, 1.8, 1e-9);
  EXPECT_NEAR(p.at(2.5).y, -1.8, 1e-9);                               // first pass
  EXPECT_NEAR(p.at(5.0 + 0.6 * pi + 2.5).y, -0.6, 1e-9);              // second pass
  EXPECT_NEAR(std::cos(p.at(5.0 + 0.6 * pi + 2.5).yaw), -1.0, 1e-9);  // heading -x
}

TEST(Motion, PerfectOdometryFollowsTheTruth) {
  const Path p = Path::boustrophedon({-0.6, 0.6}, 0.0, 4.0);
  OdometryModel m;
  m.left_scale_error = m.right_scale_error = m.slip_noise = 0.0;
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(p, 0.4, m, 1, &truth, &odom);
  ASSERT_EQ(truth.size(), odom.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(odom[i].pose.x, truth[i].pose.x, 2e-3);
    EXPECT_NEAR(odom[i].pose.y, truth[i].pose.y, 2e-3);
  }
}

TEST(Motion, WheelErrorsMakeDeadReckoningDrift) {
  const Path p = Path::boustrophedon({-1.8, -0.6, 0.6, 1.8}, -0.5, 4.5);
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(p, 0.2, OdometryModel{}, 1, &truth, &odom);
  double sum = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    sum += std::hypot(odom[i].pose.x - truth[i].pose.x, odom[i].pose.y - truth[i].pose.y);
  }
  const double mean = sum / truth.size();
  // The afpcp paper's dead reckoning errs 0.13-0.23 m on average over such runs.
  EXPECT_GT(mean, 0.05);
  EXPECT_LT(mean, 0.4);
}

}  // namespace
}  // namespace agrimap::agrisim
