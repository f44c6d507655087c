#include "maize.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace agrimap::agrisim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Height the blade rises above its node: the blade's profile is w(s) = s sin(rise) - c s^2
// with c chosen so that the tip droops 10 % of the length below the node.
double curvature(double rise, double length) { return (std::sin(rise) + 0.1) / length; }
double leaf_top(double rise, double length) {
  return std::sin(rise) * std::sin(rise) / (4.0 * curvature(rise, length));
}

Vec3 f3(const Eigen::Vector3d& v) { return v.cast<float>(); }

}  // namespace

agrimap::Expected<GrowthStage> parse_growth_stage(const std::string& days) {
  if (days == "20") return GrowthStage::kDay20;
  if (days == "48") return GrowthStage::kDay48;
  if (days == "60") return GrowthStage::kDay60;
  if (days == "95") return GrowthStage::kDay95;
  return agrimap::Error{"growth stage '" + days + "' is not one of 20, 48, 60, 95 (days)"};
}

int growth_days(GrowthStage s) {
  switch (s) {
    case GrowthStage::kDay20:
      return 20;
    case GrowthStage::kDay48:
      return 48;
    case GrowthStage::kDay60:
      return 60;
    case GrowthStage::kDay95:
      return 95;
  }
  return 0;
}

StageShape stage_shape(GrowthStage s) {
  switch (s) {
    case GrowthStage::kDay20:
      return {0.40, 0.008, 5, 0.30, 0.04};
    case GrowthStage::kDay48:
      return {0.73, 0.010, 9, 0.55, 0.07};
    case GrowthStage::kDay60:
      return {0.82, 0.012, 11, 0.65, 0.08};
    case GrowthStage::kDay95:
      return {2.12, 0.013, 14, 0.85, 0.09};
  }
  return {};
}

double MaizeField::ground(double x, double y) const {
  double z = config.slope_along * x + config.slope_across * y;
  for (const Bump& b : bumps) {
    const double d2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y);
    z += b.height * std::exp(-0.5 * d2 / (b.sigma * b.sigma));
  }
  return z;
}

MaizeField build_maize_field(const MaizeConfig& c) {
  MaizeField f;
  f.config = c;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double half_w = 0.5 * (c.rows - 1) * c.row_spacing;
  f.x_min = -c.headland, f.x_max = c.row_length + c.headland;
  f.y_min = -half_w - c.headland, f.y_max = half_w + c.headland;
  const double area = (f.x_max - f.x_min) * (f.y_max - f.y_min);
  const int bumps = static_cast<int>(std::lround(c.bumps_per_100m2 * area / 100.0));
  for (int i = 0; i < bumps; ++i) {
    const double sign = u(rng) < 0.6 ? 1.0 : -1.0;  // more bumps than hollows
    f.bumps.push_back(
        {f.x_min + (f.x_max - f.x_min) * u(rng), f.y_min + (f.y_max - f.y_min) * u(rng),
         sign * c.bump_height * (0.5 + u(rng)), c.bump_radius * (0.6 + 0.8 * u(rng))});
  }
  // Terrain mesh on a regular grid; the cells are small against the bumps' radius, so the
  // mesh stays within a millimetre or so of ground().
  const int nx = std::max(1, static_cast<int>(std::ceil((f.x_max - f.x_min) / c.mesh_step)));
  const int ny = std::max(1, static_cast<int>(std::ceil((f.y_max - f.y_min) / c.mesh_step)));
  std::vector<Vec3> vertices;
  vertices.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = f.x_min + (f.x_max - f.x_min) * i / nx;
      const double y = f.y_min + (f.y_max - f.y_min) * j / ny;
      vertices.emplace_back(static_cast<float>(x), static_cast<float>(y),
                            static_cast<float>(f.ground(x, y)));
    }
  }
  std::vector<unsigned> tris;
  tris.reserve(static_cast<std::size_t>(nx) * ny * 6);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto a = static_cast<unsigned>(j * (nx + 1) + i), b = a + 1,
                 d = a + static_cast<unsigned>(nx + 1), e = d + 1;
      tris.insert(tris.end(), {a, b, e, a, e, d});
    }
  }
  f.fixed.add_mesh(vertices, tris, Cls::kGround, 0);

  const StageShape shape = stage_shape(c.stage);
  const int per_row = std::max(1, static_cast<int>(std::floor(c.row_length / c.plant_spacing)));
  std::uint32_t id = 1;
  for (int r = 0; r < c.rows; ++r) {
    const double y_row = -half_w + r * c.row_spacing;
    f.row_y.push_back(y_row);
    for (int k = 0; k < per_row; ++k, ++id) {
      MaizePlant p;
      p.id = id;
      p.row = r;
      p.x = (k + 0.5) * c.plant_spacing + c.plant_jitter * n(rng);
      p.y = y_row + c.plant_jitter * n(rng);
      p.z = f.ground(p.x, p.y);
      const double scale = std::max(0.3, 1.0 + c.height_spread * n(rng));
      p.height = shape.height * scale;
      p.stalk_radius = shape.stalk_radius * (0.85 + 0.3 * u(rng));
      const int nl = shape.leaves;
      const double plane = 0.5 * kPi + 0.5 * n(rng);  // leaves grow across the row, roughly
      std::vector<double> lengths(static_cast<std::size_t>(nl)), rises(lengths.size());
      for (int i = 0; i < nl; ++i) {
        lengths[i] = shape.leaf_length * scale * (0.55 + 0.45 * std::sin(kPi * (i + 1) / (nl + 1)));
        rises[i] = (25.0 + 35.0 * i / std::max(1, nl - 1)) * kPi / 180.0;
      }
      // Below the tassel stage the top leaf makes the plant's height; at 95 days the stalk
      // with its tassel does and the leaves end lower.
      const double top_node = c.stage == GrowthStage::kDay95
                                  ? 0.8 * p.height
                                  : p.height - leaf_top(rises.back(), lengths.back());
      p.stalk_height = c.stage == GrowthStage::kDay95 ? p.height : top_node;
      for (int i = 0; i < nl; ++i) {
        Leaf l;
        const double zn = top_node * (0.1 + 0.9 * (i + 1) / nl);
        const double az = plane + kPi * (i % 2) + 0.3 * n(rng);
        l.node = Eigen::Vector3d(p.x + p.stalk_radius * std::cos(az),
                                 p.y + p.stalk_radius * std::sin(az), p.z + zn);
        l.azimuth = az;
        l.rise = rises[i];
        l.length = lengths[i];
        l.width = shape.leaf_width * (0.8 + 0.4 * u(rng));
        l.phase = 2 * kPi * u(rng);
        l.freq = 0.6 + 0.8 * u(rng);
        p.leaves.push_back(l);
      }
      f.fixed.add_cylinder(static_cast<float>(p.x), static_cast<float>(p.y),
                           static_cast<float>(p.stalk_radius), static_cast<float>(p.z - 0.05),
                           static_cast<float>(p.z + p.stalk_height), Cls::kStem, p.id);
      f.plants.push_back(std::move(p));
    }
  }
  f.fixed.commit();
  return f;
}

void MaizeField::leaves_at(double t, Scene* out) const {
  out->clear();
  const Eigen::Vector3d wind_dir(0.0, 1.0, 0.0);  // wind blows across the rows
  for (const MaizePlant& p : plants) {
    for (const Leaf& l : p.leaves) {
      const Eigen::Vector3d h(std::cos(l.azimuth), std::sin(l.azimuth), 0.0);
      const Eigen::Vector3d side(-h.y(), h.x(), 0.0);
      const double k = curvature(l.rise, l.length);
      const double sway = config.wind * std::sin(2 * kPi * l.freq * t + l.phase);
      const double flutter = 0.3 * config.wind * std::sin(2 * kPi * 1.7 * l.freq * t + 2 * l.phase);
      // Discs of radius 0.5 w (1 - 0.6 s / L), each 1.2 radii after the last: a blade that
      // narrows to the tip without holes.
      for (double s = 0.0; s < l.length;) {
        const double r = 0.5 * l.width * (1.0 - 0.6 * s / l.length);
        s += 0.6 * r;
        const double q = std::min(s, l.length) / l.length;  // bends more towards the tip
        Eigen::Vector3d c = l.node + s * std::cos(l.rise) * h +
                            (s * std::sin(l.rise) - k * s * s) * Eigen::Vector3d::UnitZ();
        c += q * q * (sway * wind_dir + flutter * Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d tangent =
            (std::cos(l.rise) * h + (std::sin(l.rise) - 2 * k * s) * Eigen::Vector3d::UnitZ())
                .normalized();
        out->add_disc(f3(c), f3(tangent.cross(side)), static_cast<float>(r), Cls::kLeaf, p.id);
        s += 0.6 * r;
      }
    }
  }
  out->commit();
}

}  // namespace agrimap::agrisim
