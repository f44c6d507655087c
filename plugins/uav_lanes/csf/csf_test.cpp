// CSF on a synthetic sloped terrain with buildings and trees: ground precision and recall,
// the cloth against the true surface, bad input, cancel, and the speed on 1 M points.
#include "csf.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

namespace agrimap::csf {
namespace {

// True terrain [m]: a 5 % / 3 % slope with a 0.3 m swell.
double terrain(double x, double y) { return 0.05 * x + 0.03 * y + 0.3 * std::sin(x / 8.0); }

struct Scene {
  std::vector<float> xyz;        // packed x y z
  std::vector<std::uint8_t> gt;  // 1 ground
  void add(double x, double y, double z, bool ground) {
    xyz.insert(xyz.end(), {float(x), float(y), float(z)});
    gt.push_back(ground);
  }
  PointView view() const { return {xyz.data(), gt.size(), 3 * sizeof(float)}; }
};

struct Box {
  double x, y, size, height;
};
struct Tree {
  double x, y, crown_radius, crown_base;
};
const Box kBoxes[] = {{10, 10, 8, 4}, {40, 15, 12, 6}, {25, 45, 6, 3}};
const Tree kTrees[] = {
    {50, 50, 2.5, 2.0}, {8, 40, 2.0, 1.5}, {30, 28, 3.0, 2.5}, {52, 32, 2.0, 1.8}};

bool under_box(double x, double y) {
  for (const Box& b : kBoxes) {
    if (std::abs(x - b.x) < b.size / 2 && std::abs(y - b.y) < b.size / 2) return true;
  }
  return false;
}
// Terrain hidden by a roof or a crown, or within `margin` [m] of one.
bool unseen(double x, double y, double margin = 1.0) {
  for (const Tree& t : kTrees) {
    if (std::hypot(x - t.x, y - t.y) < t.crown_radius + margin) return true;
  }
  for (const Box& b : kBoxes) {
    const double h = b.size / 2 + margin;
    if (std::abs(x - b.x) < h && std::abs(y - b.y) < h) return true;
  }
  return false;
}

// `size` x `size` m, `density` points/m^2 of ground where no box stands; box roofs and
// walls, tree crowns (upper half-spheres seen from above) and trunks.
Scene make_scene(double size, double density, unsigned seed = 7) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  const auto n = static_cast<std::size_t>(size * size * density);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = size * u(rng), y = size * u(rng);
    if (under_box(x, y)) {
      for (const Box& b : kBoxes) {
        if (std::abs(x - b.x) < b.size / 2 && std::abs(y - b.y) < b.size / 2) {
          s.add(x, y, terrain(b.x, b.y) + b.height + noise(rng), false);
        }
      }
      continue;
    }
    bool crown = false;
    for (const Tree& t : kTrees) {
      const double d = std::hypot(x - t.x, y - t.y);
      if (d < t.crown_radius) {
        const double top = std::sqrt(t.crown_radius * t.crown_radius - d * d);
        s.add(x, y, terrain(t.x, t.y) + t.crown_base + t.crown_radius + top, false);
        crown = true;
      }
    }
    if (!crown) s.add(x, y, terrain(x, y) + noise(rng), true);
  }
  for (const Box& b : kBoxes) {  // walls, 20 points per metre of height and perimeter
    for (double a = -b.size / 2; a < b.size / 2; a += 0.25) {
      for (double h = 0.2; h < b.height; h += 0.25) {
        const double z = terrain(b.x, b.y) + h;
        s.add(b.x + a, b.y - b.size / 2, z, false);
        s.add(b.x + b.size / 2, b.y + a, z, false);
      }
    }
  }
  for (const Tree& t : kTrees) {  // trunks
    for (double h = 0.3; h < t.crown_base + t.crown_radius; h += 0.1) {
      s.add(t.x + 0.15, t.y, terrain(t.x, t.y) + h, false);
    }
  }
  return s;
}

struct Pr {
  double precision, recall;
};
Pr ground_pr(const Scene& s, const CsfResult& r) {
  double tp = 0, fp = 0, fn = 0;
  for (std::size_t k = 0; k < s.gt.size(); ++k) {
    tp += r.ground[k] && s.gt[k];
    fp += r.ground[k] && !s.gt[k];
    fn += !r.ground[k] && s.gt[k];
  }
  return {tp / (tp + fp), tp / (tp + fn)};
}

TEST(Csf, FindsTheGroundOfASlopedTerrainWithBuildingsAndTrees) {
  const Scene s = make_scene(60.0, 10.0);
  const CsfResult r = run_csf(s.view(), CsfOptions{});
  ASSERT_TRUE(r.ok()) << r.error;
  const Pr pr = ground_pr(s, r);
  // Wall and trunk points within 0.5 m of the ground (about 1 % of all) are ground to CSF.
  EXPECT_GT(pr.precision, 0.98);
  EXPECT_GT(pr.recall, 0.98);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.iterations, 500);
  EXPECT_EQ(r.cloth.resolution, 0.5);
  EXPECT_EQ(r.cloth.width, 123);  // 60 m / 0.5 m + a particle of margin each side + 1
}

TEST(Csf, ClothLiesOnTheTrueSurface) {
  const Scene s = make_scene(60.0, 10.0);
  const CsfResult r = run_csf(s.view(), CsfOptions{});
  ASSERT_TRUE(r.ok()) << r.error;
  double worst_open = 0.0, worst_box = 0.0, sum = 0.0;
  int n = 0;
  for (double x = 1.0; x < 59.0; x += 0.5) {
    for (double y = 1.0; y < 59.0; y += 0.5) {
      const double e = std::abs(r.cloth.height_at(x, y) - terrain(x, y));
      double& worst = unseen(x, y) ? worst_box : worst_open;
      worst = std::max(worst, e);
      sum += e;
      ++n;
    }
  }
  std::printf("cloth error: mean %.3f m, worst %.3f m where seen, %.3f m under roofs and crowns\n",
              sum / n, worst_open, worst_box);
  EXPECT_LT(sum / n, 0.05);     // [m] mean over the field, under the buildings included
  EXPECT_LT(worst_open, 0.15);  // [m] where the terrain was seen, 1 m (2 particles) off objects
  // [m] the cloth sags into the 12 m building's footprint (24 particles at 0.5 m): CSF's
  // equilibrium sag; a coarser cloth_resolution bridges it (see the next bound).
  EXPECT_LT(worst_box, 1.5);
  CsfOptions coarse;
  coarse.cloth_resolution = 1.0;
  const CsfResult c = run_csf(s.view(), coarse);
  EXPECT_LT(std::abs(c.cloth.height_at(40, 15) - terrain(40, 15)), 0.5);
}

TEST(Csf, RigidnessOneFollowsASteepSlopeBetterThanThree) {
  Scene s;  // a 30 deg ramp then a plateau
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 40.0);
  for (int k = 0; k < 16000; ++k) {
    const double x = u(rng), y = u(rng);
    s.add(x, y, 0.577 * std::min(x, 20.0), true);
  }
  CsfOptions flat, steep;
  steep.rigidness = 1;
  const double r3 = ground_pr(s, run_csf(s.view(), flat)).recall;
  const double r1 = ground_pr(s, run_csf(s.view(), steep)).recall;
  EXPECT_GE(r1, r3);
  EXPECT_GT(r1, 0.99);
}

TEST(Csf, BadInputGivesMessagesNotCrashes) {
  EXPECT_EQ(run_csf({}, CsfOptions{}).error, "the cloud has no points");
  std::vector<float> nan = {NAN, 0.0f, 1.0f};
  EXPECT_EQ(run_csf({nan.data(), 1}, CsfOptions{}).error, "no point has finite coordinates");
  CsfOptions bad;
  bad.rigidness = 4;
  std::vector<float> one = {1.0f, 2.0f, 3.0f};
  EXPECT_EQ(run_csf({one.data(), 1}, bad).error, "rigidness must be 1, 2 or 3");
  bad = {};
  bad.cloth_resolution = 0.0;
  EXPECT_EQ(validate(bad), "cloth_resolution must be > 0 m");
  const CsfResult single = run_csf({one.data(), 1}, CsfOptions{});
  ASSERT_TRUE(single.ok()) << single.error;
  EXPECT_EQ(single.ground, std::vector<std::uint8_t>{1});
  EXPECT_NEAR(single.cloth.height_at(1.0, 2.0), 3.0, 1e-6);
  std::vector<float> mixed = {0, 0, 0, NAN, 1, 1, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const CsfResult m = run_csf({mixed.data(), 5}, CsfOptions{});
  EXPECT_EQ(m.skipped, 1u);
  EXPECT_EQ(m.ground, (std::vector<std::uint8_t>{1, 0, 1, 1, 1}));
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], "1 points with non-finite coordinates left out");
}

TEST(Csf, ProgressHookCancels) {
  const Scene s = make_scene(20.0, 5.0);
  int calls = 0;
  const CsfResult r = run_csf(s.view(), CsfOptions{}, [&](int it, int total) {
    EXPECT_EQ(it, calls);
    EXPECT_EQ(total, 500);
    return ++calls < 3;
  });
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(r.ground.empty());
}

TEST(Csf, FiltersAMillionPointsQuickly) {
  const Scene s = make_scene(100.0, 100.0);  // 1.0 M points on 1 ha
  const auto t0 = std::chrono::steady_clock::now();
  const CsfResult r = run_csf(s.view(), CsfOptions{});
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.ok());
  const double rate = static_cast<double>(s.gt.size()) / secs;
  std::printf("CSF: %zu points in %.3f s = %.2f M points/s, %d iterations\n", s.gt.size(), secs,
              rate / 1e6, r.iterations);
  // [points/s] the issue aims at 1 M/s; measured 1.7-2.2 M/s on the shared 2-core machine,
  // the bound leaves room for a busy neighbour.
  EXPECT_GT(rate, 0.7e6);
  EXPECT_GT(ground_pr(s, r).precision, 0.99);
}

}  // namespace
}  // namespace agrimap::csf
