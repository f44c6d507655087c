// Writes a greenhouse-like test cloud at build time (the GUI tests' box-ROI fixture), so the
// repository carries no binary data: a floor, three suspended crop rows (3.985 m long, 1.3 m
// high, 1.2 m apart, a plant every 0.2 m, as in the afpcp paper's greenhouse), support rods, side
// walls and a few stray returns. Deterministic (fixed seed), so the file's bytes never change
// between builds.
#include <cmath>
#include <cstdio>
#include <random>

#include "io/cloud/cloud_io.h"

namespace {

using agrimap::Cloud;
using agrimap::PointXYZIRT;

void add(Cloud& c, double x, double y, double z, float intensity) {
  PointXYZIRT p{};
  p.x = static_cast<float>(x), p.y = static_cast<float>(y), p.z = static_cast<float>(z);
  p.intensity = intensity;
  c.push_back(p);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.pcd\n", argv[0]);
    return 2;
  }
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> leaf(0.0, 0.12), noise(0.0, 0.01);
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 30000; ++i) {  // floor, 6 m x 4.4 m
    add(*cloud, -0.5 + 6.0 * u(rng), -2.2 + 4.4 * u(rng), noise(rng), 20.f);
  }
  for (int row = -1; row <= 1; ++row) {
    const double y = 1.2 * row;
    for (int plant = 0; plant <= 19; ++plant) {
      const double x = 0.5 + 0.2 * plant;
      for (int i = 0; i < 300; ++i) {  // support rod
        add(*cloud, x + noise(rng), y + noise(rng), 1.3 * u(rng), 80.f);
      }
      for (int i = 0; i < 900; ++i) {  // canopy, denser towards the top
        const double z = 1.3 * std::sqrt(u(rng));
        add(*cloud, x + leaf(rng), y + 0.6 * leaf(rng), z, 50.f + 30.f * static_cast<float>(z));
      }
    }
  }
  for (int side = -1; side <= 1; side += 2) {  // walls
    for (int i = 0; i < 12000; ++i) {
      add(*cloud, -0.5 + 6.0 * u(rng), 2.2 * side + noise(rng), 2.5 * u(rng), 120.f);
    }
  }
  for (int i = 0; i < 150; ++i) {  // stray returns (dust, insects)
    add(*cloud, -0.5 + 6.0 * u(rng), -2.0 + 4.0 * u(rng), 1.6 + 1.5 * u(rng), 5.f);
  }
  agrimap::PointCloudFrame frame;
  frame.frame_id = "greenhouse";
  frame.cloud = cloud;
  frame.fields = {"x", "y", "z", "intensity"};
  const auto status = agrimap::io::write_cloud_file(argv[1], frame);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.error().c_str());
    return 1;
  }
  return 0;
}
