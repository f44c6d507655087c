// The UAV lane-mapping paper's orchards (Sec. 2.1-2.3): a photogrammetry-like coloured point
// cloud of berry or apple rows, 700 (berry field) to 1600 (apple orchard) points/m^2, with
// missing plants, inter-row grass, branches overarching the lanes, trellis poles and a
// hedge of other vegetation along the field edge, in a projected CRS (EPSG:25833 by
// default). Points come from rays cast down at the scene from many viewing directions (up to
// 25 deg off nadir, like a nadir plus oblique survey), so mostly tops and some sides are
// seen, with a few centimetres of reconstruction noise.
//
// Besides the cloud it makes the references the paper evaluates against: RTK-like pole
// positions, a label raster (drivable / crop row / crops / other vegetation / obstacle) and
// the reference centre lanes between the pole lines of adjacent rows.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/las/las_reader.h"
#include "model/expected.h"
#include "model/occupancy_grid.h"
#include "pipeline/context.h"

namespace agrimap::agrisim {

struct UavConfig {
  std::string crop = "berry";  // berry | apple
  double area_ha = 0.25;       // [ha] area of the rows (the field without its headlands)
  double row_length = 50.0;    // [m]
  double row_spacing = 0.0;    // [m] row centre to row centre; 0: 2.0 berry, 4.5 apple
  double plant_spacing = 0.0;  // [m] along the row; 0: 0.6 berry, 1.0 apple
  double density = 700.0;      // [points/m^2] over the whole surveyed extent
  double noise = 0.02;         // [m] std of the reconstruction error per axis
  double missing_plants = 0.08;
  double grass_cover = 0.5;   // share of the lanes covered by grass tufts
  double overarching = 0.15;  // share of plants with a branch reaching into the lane
  double pole_spacing = 6.0;  // [m] trellis poles along each row (and one at each end)
  double row_bend = 0.3;      // [m] amplitude of the rows' sideways bend
  double row_bearing = 10.0;  // [deg] rows' direction, clockwise from grid north
  double headland = 4.0;      // [m] around the rows
  double easting = 361400.0, northing = 5815300.0, elevation = 38.0;  // field corner, CRS
  int epsg = 25833;
  double raster_resolution = 0.1;  // [m/cell] of the label raster
  std::uint64_t seed = 1;
};

// Classes of the label raster (the paper's Sec. 2.6).
enum class Label : std::int8_t {
  kDrivable = 1,
  kCropRow = 2,
  kCrops = 3,
  kOtherVegetation = 4,
  kObstacle = 5
};

// ASPRS classes of the cloud.
inline constexpr std::uint8_t kLasGround = 2, kLasGrass = 3, kLasOtherVegetation = 4, kLasCrop = 5,
                              kLasPole = 64;

struct UavPole {
  int id, row;
  Eigen::Vector3d position;  // CRS [m], foot of the pole
  double height, radius;     // [m]
};

struct UavScene {
  UavConfig config;            // with the crop defaults filled in
  agrimap::io::LasData cloud;  // origin = the field corner in the CRS
  std::vector<UavPole> poles;
  std::vector<std::vector<Eigen::Vector2d>> lanes;  // CRS polylines [m]
  agrimap::OccupancyGrid labels;                    // Label values, georeferenced
  std::size_t plants = 0, missing = 0, rows = 0;
  double surveyed_area = 0.0;  // [m^2] extent the points cover
};

// Errors name the bad parameter. Progress and cancel through ctx.
agrimap::Expected<UavScene> simulate_uav(const UavConfig& config, agrimap::pipeline::Context& ctx);

}  // namespace agrimap::agrisim
