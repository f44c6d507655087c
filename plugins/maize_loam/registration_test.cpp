// Odometry recovers a known 6-DoF motion of a synthetic stalk field; too few stalks or a jump
// keep the prior with a warning; tracking keeps instance ids and promotes candidates.
#include "registration.h"

#include <gtest/gtest.h>

#include <random>

#include "tracker.h"

namespace agrimap::maize {
namespace {

// Stalks on rows 0.6 m apart, 0.25 m along them, 1.5-6 m ahead; points from 0.05 to 0.8 m
// over the ground z = -1.2 + 0.02 x, in the reference sweep's level frame.
struct StalkField {
  std::vector<StalkFeature> stalks;
  std::vector<Eigen::Vector3d> ground;
  GroundResult planes;
};

StalkField make_field() {
  StalkField f;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.005);
  for (double y = -1.5; y <= 1.5; y += 0.6) {
    for (double x = 1.5; x < 6.0; x += 0.25) {
      StalkFeature s;
      const double g = -1.2 + 0.02 * x;
      s.line = {Eigen::Vector3d(x, y, g + 0.27), Eigen::Vector3d::UnitZ()};
      for (double h = 0.05; h < 0.8; h += 0.05)
        s.points.emplace_back(x + n(rng), y + n(rng), g + h);
      s.plant = static_cast<std::uint32_t>(f.stalks.size() + 1);
      f.stalks.push_back(s);
    }
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const double x = 1.5 + 8 * u(rng), y = -4 + 8 * u(rng);
    f.ground.emplace_back(x, y, -1.2 + 0.02 * x + n(rng));
  }
  GroundSlice s;
  s.r_max = 1e9;
  s.plane.n = Eigen::Vector3d(-0.02, 0, 1).normalized();
  s.plane.d = 1.2 * s.plane.n.z();
  f.planes.slices.push_back(s);
  return f;
}

// One sweep's motion at 0.5 m/s and 10 Hz with some turn, pitch and roll (5 cm, 0.46 deg
// yaw): within the association gate from an identity prior.
Eigen::Isometry3d motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.008, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.006, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.005, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.05, -0.02, 0.01);
  return T;
}

// The field seen from the sweep at T_ref_cur.
std::vector<StalkFeature> seen_from(const StalkField& f, const Eigen::Isometry3d& T_ref_cur,
                                    std::vector<Eigen::Vector3d>* ground) {
  const Eigen::Isometry3d T = T_ref_cur.inverse();
  std::vector<StalkFeature> out = f.stalks;
  for (auto& s : out) {
    for (auto& p : s.points) p = T * p;
    s.line = {T * s.line.point, T.rotation() * s.line.dir};
  }
  ground->clear();
  for (const auto& p : f.ground) ground->push_back(T * p);
  return out;
}

std::vector<Line> lines(const std::vector<StalkFeature>& f) {
  std::vector<Line> l;
  for (const auto& s : f) l.push_back(s.line);
  return l;
}

TEST(Registration, RecoversAKnown6DofMotion) {
  const StalkField f = make_field();
  std::vector<Eigen::Vector3d> ground;
  const auto cur = seen_from(f, motion(), &ground);
  const auto ref = lines(f.stalks);
  const auto match = associate(cur, Eigen::Isometry3d::Identity(), ref, AssociationOptions{});
  int correct = 0;
  for (std::size_t i = 0; i < match.size(); ++i) correct += match[i] == static_cast<int>(i);
  EXPECT_GE(correct, static_cast<int>(0.9 * match.size()));
  const auto r =
      register_stalks(cur, match, ref, ground, RefGround{&f.planes, Eigen::Isometry3d::Identity()},
                      Eigen::Isometry3d::Identity(), RegistrationOptions{});
  EXPECT_FALSE(r.used_prior);
  const Eigen::Isometry3d err = motion().inverse() * r.T_ref_cur;
  EXPECT_LT(err.translation().norm(), 0.005) << r.T_ref_cur.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(err.rotation()).angle(), 0.002);
}

// The same in a world frame where the reference sweep lies at T_world_ref (the odometry's
// formulation): lines and ground planes come from that sweep, moved into the world.
TEST(Registration, RecoversTheMotionInAWorldFrame) {
  const StalkField f = make_field();
  std::vector<Eigen::Vector3d> ground;
  const auto cur = seen_from(f, motion(), &ground);
  Eigen::Isometry3d T_world_ref = Eigen::Isometry3d::Identity();
  T_world_ref.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_ref.translation() = Eigen::Vector3d(3.0, -7.0, 1.3);
  std::vector<Line> ref;
  for (const auto& l : lines(f.stalks))
    ref.push_back({T_world_ref * l.point, T_world_ref.rotation() * l.dir});
  const auto match = associate(cur, T_world_ref, ref, AssociationOptions{});
  const auto r = register_stalks(cur, match, ref, ground, RefGround{&f.planes, T_world_ref},
                                 T_world_ref, RegistrationOptions{});
  EXPECT_FALSE(r.used_prior);
  const Eigen::Isometry3d err = (T_world_ref * motion()).inverse() * r.T_ref_cur;
  EXPECT_LT(err.translation().norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(err.rotation()).angle(), 0.002);
}

TEST(Registration, TooFewStalksKeepThePriorWithAWarning) {
  const StalkField f = make_field();
  std::vector<Eigen::Vector3d> ground;
  auto cur = seen_from(f, motion(), &ground);
  cur.resize(2);
  const Eigen::Isometry3d prior = motion();
  const auto ref = lines(f.stalks);
  const auto match = associate(cur, prior, ref, AssociationOptions{});
  const auto r = register_stalks(cur, match, ref, ground,
                                 RefGround{&f.planes, Eigen::Isometry3d::Identity()}, prior, {});
  EXPECT_TRUE(r.used_prior);
  EXPECT_TRUE(r.T_ref_cur.isApprox(prior));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "2 stalks matched (fewer than 3): the motion prior is kept");
}

TEST(Registration, AJumpBeyondTheLimitIsRefused) {
  const StalkField f = make_field();
  std::vector<Eigen::Vector3d> ground;
  const auto cur = seen_from(f, motion(), &ground);
  const auto ref = lines(f.stalks);
  const auto match = associate(cur, Eigen::Isometry3d::Identity(), ref, AssociationOptions{});
  RegistrationOptions o;
  o.max_correction = 0.02;  // the true motion is 5.5 cm
  const auto r =
      register_stalks(cur, match, ref, ground, RefGround{&f.planes, Eigen::Isometry3d::Identity()},
                      Eigen::Isometry3d::Identity(), o);
  EXPECT_TRUE(r.used_prior);
  EXPECT_TRUE(r.T_ref_cur.isApprox(Eigen::Isometry3d::Identity()));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("over the limit"), std::string::npos);
}

TEST(Tracking, IdsSurviveASweepAndNewStalksAreCandidates) {
  const StalkField f = make_field();
  auto g = std::make_shared<GroundResult>(f.planes);
  Sweep s0{f.stalks, g, f.ground, std::nullopt};
  const auto u0 = odometry_step(nullptr, s0, Eigen::Isometry3d::Identity(), {});
  Sweep s1;
  s1.features = seen_from(f, motion(), &s1.ground_points);
  s1.features.pop_back();
  s1.ground = g;
  s1.odom_delta = Eigen::Isometry3d::Identity();
  const auto u1 = odometry_step(u0.state.get(), s1, Eigen::Isometry3d::Identity(), {});
  EXPECT_FALSE(u1.registration.used_prior);
  ASSERT_EQ(u1.tracked.size(), f.stalks.size() - 1);
  int same = 0;
  for (std::size_t i = 0; i < u1.tracked.size(); ++i) same += u1.tracked[i].id == u0.tracked[i].id;
  EXPECT_GE(same, static_cast<int>(0.9 * u1.tracked.size()));
  EXPECT_EQ(u1.promoted, 0);  // each was a candidate until now
  EXPECT_EQ(u1.state->matched, same);
  EXPECT_EQ(u1.state->correct, same);
  EXPECT_TRUE(u1.state->T_world_level.isApprox(motion(), 1e-2));
}

}  // namespace
}  // namespace agrimap::maize
