// The ground step: CSF on the cloud, ground as LAS class 2 (everything else class 1,
// unclassified), points more than max_height above the cloth dropped (paper Sec. 2.3: the
// tallest platform, 2.0 m). The cloth is a product of its own for the grid step.
#pragma once

#include <memory>

#include "csf.h"
#include "ground_tiles.h"
#include "model/cloud.h"
#include "model/expected.h"
#include "pipeline/context.h"

namespace agrimap::csf {
// Approximate memory of a cloth [bytes], for the step cache.
inline std::size_t product_bytes(const Cloth& c) { return sizeof(c) + c.z.size() * sizeof(float); }
}  // namespace agrimap::csf

namespace agrimap::uav {

inline constexpr std::uint8_t kClassGround = 2, kClassOther = 1;  // ASPRS

struct GroundOptions {
  csf::CsfOptions csf;
  double max_height = 2.0;  // [m] above the cloth; higher points are dropped
  // [m per unit] of a cloud without a known unit (no CRS, e.g. a LAS in feet without its
  // VLRs): its points are scaled to metres so that every metre parameter means metres. 1:
  // metres. A cloud whose CRS names its unit is converted by the reader; it must stay 1 then.
  double unit_m = 1.0;
  TileOptions tiles;  // CSF in overlapping tiles above tiles.tile_points points
};

struct GroundResult {
  PointCloudFrame cloud;  // kept points, labels = ASPRS class, records and georef kept
  csf::Cloth cloth;       // in the cloud's frame [m]
  std::size_t ground = 0, dropped = 0;
  int iterations = 0;
  int tiles = 1;  // CSF tiles run (1: untiled)
  bool converged = false;
};

// The kept cloud is in metres (scaled by unit_m, its georef's metres_per_unit set to it, so
// CRS coordinates stay as stored). Errors: CSF's (bad options, no finite point), unit_m
// given for a cloud whose CRS names its unit, "cancelled". Progress and cancel through ctx;
// warnings (non-finite points) go to ctx. When the input carries classes (LAS), the
// precision / recall of CSF's ground against class 2 are reported as metrics.
Expected<GroundResult> filter_ground(const PointCloudFrame& in, const GroundOptions& options,
                                     pipeline::Context& ctx);

}  // namespace agrimap::uav
