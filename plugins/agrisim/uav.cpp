#include "uav.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "scene.h"

namespace agrimap::agrisim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// What the label raster needs of an object: its top-view footprint in the field frame.
struct Footprint {
  Eigen::Vector2d centre;
  double radius;
  Label label;
};

// The field frame: u across the rows, v along them, z up; (0, 0) is the field corner.
struct Field {
  UavConfig c;
  int rows = 0;
  double u_max = 0, v_max = 0, crop_half_width = 0;
  Eigen::Vector2d u_axis, v_axis;  // in CRS easting/northing
  double row_u(int r, double v) const {
    return c.headland + r * c.row_spacing + c.row_bend * std::sin(kPi * v / (c.row_length + 1e-9));
  }
  Eigen::Vector2d to_crs(double u, double v) const {
    return Eigen::Vector2d(c.easting, c.northing) + u * u_axis + v * v_axis;
  }
  double ground(double u, double v) const {
    return 0.4 * std::sin(2 * kPi * v / 120.0) + 0.003 * u;
  }
};

Vec3 vec(double u, double v, double z) {
  return Vec3(static_cast<float>(u), static_cast<float>(v), static_cast<float>(z));
}

// Discs of `n` leaves inside an ellipsoid at (u, v, z) with half axes (a, b, h).
void add_canopy(Scene* s, std::vector<Footprint>* fp, std::mt19937_64& rng, double u, double v,
                double z, double a, double b, double h, int n, double r, Cls cls, std::uint32_t id,
                Label label, double taper = 0.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < n;) {
    const double x = U(rng), y = U(rng), w = U(rng);
    // A cone-like spindle when tapering: narrower towards the top.
    const double shrink = 1.0 - taper * 0.5 * (w + 1.0);
    if (x * x + y * y + w * w > 1.0) continue;
    ++i;
    const double du = a * x * shrink, dv = b * y * shrink, dz = h * w;
    const double tilt = 0.5 * kPi * std::abs(U(rng)), az = kPi * U(rng);
    s->add_disc(vec(u + du, v + dv, z + dz),
                vec(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt)),
                static_cast<float>(r), cls, id);
    fp->push_back({{u + du, v + dv}, r, label});
  }
}

}  // namespace

agrimap::Expected<UavScene> simulate_uav(const UavConfig& config, agrimap::pipeline::Context& ctx) {
  Field f;
  f.c = config;
  UavConfig& c = f.c;
  const bool apple = c.crop == "apple";
  if (!apple && c.crop != "berry") {
    return agrimap::Error{"crop '" + c.crop + "' is not one of berry, apple"};
  }
  if (c.row_spacing <= 0) c.row_spacing = apple ? 4.5 : 2.0;
  if (c.plant_spacing <= 0) c.plant_spacing = apple ? 1.0 : 0.6;
  if (!(c.area_ha > 0) || !(c.row_length > 0) || !(c.density > 0)) {
    return agrimap::Error{"area_ha, row_length and density must be positive"};
  }
  f.rows =
      std::max(2, static_cast<int>(std::lround(c.area_ha * 1e4 / (c.row_length * c.row_spacing))));
  f.u_max = 2 * c.headland + (f.rows - 1) * c.row_spacing;
  f.v_max = c.row_length + 2 * c.headland;
  f.crop_half_width = apple ? 0.6 : 0.35;
  const double b = c.row_bearing * kPi / 180.0;
  f.v_axis = Eigen::Vector2d(std::sin(b), std::cos(b));
  f.u_axis = Eigen::Vector2d(std::cos(b), -std::sin(b));

  UavScene out;
  out.rows = static_cast<std::size_t>(f.rows);
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Scene scene;
  std::vector<Footprint> fp;
  // Terrain: gentle relief on a 0.5 m mesh.
  {
    const int nu = static_cast<int>(std::ceil(f.u_max / 0.5)),
              nv = static_cast<int>(std::ceil(f.v_max / 0.5));
    std::vector<Vec3> vs;
    std::vector<unsigned> ts;
    for (int j = 0; j <= nv; ++j) {
      for (int i = 0; i <= nu; ++i) {
        const double u = f.u_max * i / nu, v = f.v_max * j / nv;
        vs.push_back(vec(u, v, f.ground(u, v)));
      }
    }
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        const auto a = static_cast<unsigned>(j * (nu + 1) + i),
                   d = a + static_cast<unsigned>(nu + 1);
        ts.insert(ts.end(), {a, a + 1, d + 1, a, d + 1, d});
      }
    }
    scene.add_mesh(vs, ts, Cls::kGround, 0);
  }
  // Rows: plants (some missing), overarching branches, trellis poles.
  std::uint32_t id = 1;
  const int slots = static_cast<int>(std::floor(c.row_length / c.plant_spacing));
  for (int r = 0; r < f.rows; ++r) {
    for (int k = 0; k < slots; ++k, ++id) {
      const double v = c.headland + (k + 0.5) * c.plant_spacing;
      const double u = f.row_u(r, v), z = f.ground(u, v);
      if (u01(rng) < c.missing_plants) {
        ++out.missing;
        continue;
      }
      ++out.plants;
      if (apple) {
        scene.add_cylinder(static_cast<float>(u), static_cast<float>(v), 0.05f,
                           static_cast<float>(z - 0.1), static_cast<float>(z + 1.2), Cls::kTrunk,
                           id);
        add_canopy(&scene, &fp, rng, u, v, z + 1.9, 0.6, 0.5, 1.1, 260, 0.05, Cls::kLeaf, id,
                   Label::kCrops, 0.8);
      } else {
        add_canopy(&scene, &fp, rng, u, v, z + 0.8, 0.35, 0.4, 0.6, 120, 0.05, Cls::kLeaf, id,
                   Label::kCrops);
      }
      if (u01(rng) < c.overarching) {  // a branch arching into a lane
        const double side = u01(rng) < 0.5 ? -1.0 : 1.0;
        const double reach = (0.3 + 0.25 * u01(rng)) * c.row_spacing;
        const double h = (apple ? 1.6 : 1.1) + 0.4 * u01(rng);
        for (double s = f.crop_half_width * 0.5; s < reach; s += 0.06) {
          const double droop = 0.25 * (s / reach) * (s / reach);
          scene.add_disc(vec(u + side * s, v + 0.1 * std::sin(9 * s), z + h - droop),
                         vec(0.2 * side, 0.1, 1.0), 0.06f, Cls::kLeaf, id);
          fp.push_back({{u + side * s, v}, 0.06, Label::kCrops});
        }
      }
    }
    const int gaps = static_cast<int>(std::ceil(c.row_length / c.pole_spacing - 1e-9));
    for (int k = 0; k <= gaps; ++k) {
      const double v = c.headland + std::min(k * c.pole_spacing, c.row_length);
      const double u = f.row_u(r, v), z = f.ground(u, v);
      const double height = apple ? 3.2 : 1.8, radius = apple ? 0.04 : 0.05;
      scene.add_cylinder(static_cast<float>(u), static_cast<float>(v), static_cast<float>(radius),
                         static_cast<float>(z - 0.2), static_cast<float>(z + height), Cls::kPole,
                         0);
      fp.push_back({{u, v}, radius, Label::kObstacle});
      const Eigen::Vector2d e = f.to_crs(u, v);
      out.poles.push_back({static_cast<int>(out.poles.size()) + 1, r,
                           Eigen::Vector3d(e.x(), e.y(), c.elevation + z), height, radius});
    }
  }
  // Reference centre lanes: midpoints of corresponding poles of adjacent rows.
  const std::size_t per_row = out.poles.size() / static_cast<std::size_t>(f.rows);
  for (int r = 0; r + 1 < f.rows; ++r) {
    std::vector<Eigen::Vector2d> lane;
    for (std::size_t k = 0; k < per_row; ++k) {
      lane.push_back(0.5 * (out.poles[r * per_row + k].position.head<2>() +
                            out.poles[(r + 1) * per_row + k].position.head<2>()));
    }
    out.lanes.push_back(lane);
  }
  // Inter-row grass and a hedge of other vegetation along the field's west edge.
  const double tuft = 0.1;
  const auto tufts =
      static_cast<std::size_t>(c.grass_cover * f.u_max * f.v_max / (kPi * tuft * tuft));
  for (std::size_t i = 0; i < tufts; ++i) {
    const double u = 2.0 + (f.u_max - 2.0) * u01(rng), v = f.v_max * u01(rng);
    bool in_row = false;
    for (int r = 0; r < f.rows && !in_row; ++r) {
      in_row = v > c.headland - 0.3 && v < c.headland + c.row_length + 0.3 &&
               std::abs(u - f.row_u(r, v)) < f.crop_half_width + 0.1;
    }
    if (in_row) continue;
    const double tilt = 0.7 * u01(rng), az = 2 * kPi * u01(rng);
    scene.add_disc(
        vec(u, v, f.ground(u, v) + 0.05 + 0.25 * u01(rng)),
        vec(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt)),
        static_cast<float>(tuft), Cls::kGrass, 0);
  }
  for (double v = 0.8; v < f.v_max; v += 1.6) {
    add_canopy(&scene, &fp, rng, 1.0, v, f.ground(1.0, v) + 1.2, 0.7, 0.9, 1.1, 160, 0.07,
               Cls::kShrub, 0, Label::kOtherVegetation);
  }
  scene.commit();
  out.config = c;
  out.surveyed_area = f.u_max * f.v_max;
  if (ctx.cancelled()) return agrimap::Error{"simulation cancelled"};

  // The survey: rays towards uniformly spread points at canopy height, from up to 25 deg off
  // nadir in every azimuth.
  auto& cloud = out.cloud;
  cloud.origin = Eigen::Vector3d(c.easting, c.northing, c.elevation);
  auto pts = std::make_shared<agrimap::Cloud>();
  const auto n = static_cast<std::size_t>(std::llround(c.density * out.surveyed_area));
  pts->reserve(n);
  cloud.classification.reserve(n);
  cloud.rgb.reserve(n);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Eigen::Vector3d sun = Eigen::Vector3d(0.4, -0.3, 0.87).normalized();
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 65536 == 0) {
      if (ctx.cancelled()) return agrimap::Error{"simulation cancelled"};
      ctx.progress(static_cast<double>(i) / static_cast<double>(n), "survey");
    }
    const double u = f.u_max * u01(rng), v = f.v_max * u01(rng);
    const double zen = 25.0 * kPi / 180.0 * std::sqrt(u01(rng)), az = 2 * kPi * u01(rng);
    const Vec3 d = vec(std::sin(zen) * std::cos(az), std::sin(zen) * std::sin(az), -std::cos(zen));
    const Vec3 target = vec(u, v, f.ground(u, v) + 1.0);
    auto hit = scene.cast(target - 80.f * d, d, 0.f, 200.f);
    if (!hit) continue;
    const Vec3 p = target - 80.f * d + hit->t * d;
    std::uint8_t cls = kLasGround;
    double rgb[3] = {0.42, 0.33, 0.22};  // bare soil
    switch (hit->cls) {
      case Cls::kGrass:
        cls = kLasGrass, rgb[0] = 0.45, rgb[1] = 0.55, rgb[2] = 0.22;
        break;
      case Cls::kShrub:
        cls = kLasOtherVegetation, rgb[0] = 0.18, rgb[1] = 0.32, rgb[2] = 0.14;
        break;
      case Cls::kLeaf:
      case Cls::kTrunk:
        cls = kLasCrop;
        if (hit->cls == Cls::kTrunk) {
          rgb[0] = 0.35, rgb[1] = 0.27, rgb[2] = 0.2;
        } else if (!apple && u01(rng) < 0.06) {
          rgb[0] = 0.55, rgb[1] = 0.05, rgb[2] = 0.12;  // berries
        } else {
          rgb[0] = 0.2, rgb[1] = 0.45, rgb[2] = 0.16;
        }
        break;
      case Cls::kPole:
        cls = kLasPole, rgb[0] = 0.62, rgb[1] = 0.6, rgb[2] = 0.55;
        break;
      default:
        break;
    }
    const double shade = 0.55 + 0.45 * std::max(0.0, hit->normal.cast<double>().dot(sun));
    std::array<std::uint16_t, 3> col;
    for (int k = 0; k < 3; ++k) {
      const double x = std::clamp(rgb[k] * shade * (1.0 + 0.08 * gauss(rng)), 0.0, 1.0);
      col[k] = static_cast<std::uint16_t>(std::lround(x * 65535.0));
    }
    // Field frame to CRS (relative to the origin), plus reconstruction noise.
    const Eigen::Vector2d e = p.x() * f.u_axis + p.y() * f.v_axis;
    agrimap::PointXYZIRT q;
    q.x = static_cast<float>(e.x() + c.noise * gauss(rng));
    q.y = static_cast<float>(e.y() + c.noise * gauss(rng));
    q.z = static_cast<float>(p.z() + c.noise * gauss(rng));
    q.intensity = 0.f;
    q.ring = 0;
    q.time = 0.f;
    pts->push_back(q);
    cloud.classification.push_back(cls);
    cloud.rgb.push_back(col);
  }
  pts->width = static_cast<std::uint32_t>(pts->size());
  pts->height = 1;
  cloud.frame.cloud = pts;
  cloud.frame.frame_id = "las";
  cloud.frame.fields = {"x", "y", "z", "classification", "red", "green", "blue"};

  // Label raster over the CRS bounding box of the field; cells outside the field: unknown.
  agrimap::GridGeometry g;
  g.resolution = c.raster_resolution;
  Eigen::Vector2d lo = f.to_crs(0, 0), hi = lo;
  for (auto [u, v] : {std::pair{f.u_max, 0.0}, {0.0, f.v_max}, {f.u_max, f.v_max}}) {
    lo = lo.cwiseMin(f.to_crs(u, v)), hi = hi.cwiseMax(f.to_crs(u, v));
  }
  lo = ((lo / g.resolution).array().floor() * g.resolution).matrix();
  g.origin = {lo.x(), lo.y(), 0.0};
  g.width = static_cast<int>(std::ceil((hi.x() - lo.x()) / g.resolution));
  g.height = static_cast<int>(std::ceil((hi.y() - lo.y()) / g.resolution));
  out.labels = agrimap::OccupancyGrid::make(g);
  out.labels.frame_id = "map";
  out.labels.geo = agrimap::GeoReference{"", c.epsg};
  const Eigen::Vector2d base(c.easting, c.northing);
  auto to_field = [&](const Eigen::Vector2d& e) {
    const Eigen::Vector2d d = e - base;
    return Eigen::Vector2d(d.dot(f.u_axis), d.dot(f.v_axis));
  };
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      const Eigen::Vector2d l = to_field(g.cell_centre(cx, cy));
      if (l.x() < 0 || l.y() < 0 || l.x() > f.u_max || l.y() > f.v_max) continue;
      Label lab = Label::kDrivable;
      if (l.y() >= c.headland && l.y() <= c.headland + c.row_length) {
        for (int r = 0; r < f.rows; ++r) {
          if (std::abs(l.x() - f.row_u(r, l.y())) <= f.crop_half_width) lab = Label::kCropRow;
        }
      }
      out.labels.at(cx, cy) = static_cast<std::int8_t>(lab);
    }
  }
  // Footprints paint over the bands; obstacles over everything, crops over other vegetation.
  auto rank = [](std::int8_t v) {
    static const int r[] = {-1, 0, 1, 3, 2, 4};
    return v >= 1 && v <= 5 ? r[v] : -1;
  };
  for (const Footprint& p : fp) {
    const Eigen::Vector2d e = f.to_crs(p.centre.x(), p.centre.y());
    // At least the cell the centre lies in (a pole is thinner than a cell).
    const double rad = std::max(p.radius, 0.71 * g.resolution);
    const Eigen::Vector2i a = g.world_to_cell(e.array() - rad),
                          z = g.world_to_cell(e.array() + rad);
    for (int cy = std::max(0, a.y()); cy <= std::min(g.height - 1, z.y()); ++cy) {
      for (int cx = std::max(0, a.x()); cx <= std::min(g.width - 1, z.x()); ++cx) {
        if ((g.cell_centre(cx, cy) - e).norm() > rad) continue;
        auto& cell = out.labels.at(cx, cy);
        if (cell >= 0 && rank(static_cast<std::int8_t>(p.label)) > rank(cell)) {
          cell = static_cast<std::int8_t>(p.label);
        }
      }
    }
  }
  ctx.progress(1.0, "survey");
  return out;
}

}  // namespace agrimap::agrisim
