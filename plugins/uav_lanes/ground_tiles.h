// CSF in overlapping tiles: a cloud of more than `tile_points` points is cut into a grid of
// square tiles of about that many points each; CSF runs on each tile grown by `overlap` on
// every side, and each point takes its class (and each particle of one cloth over the whole
// cloud its height) from the tile whose core holds it. CSF's working memory is then that of
// one tile; the cloth's rigidity makes the result the untiled one where the overlap is wider
// than what the cloth bridges (buildings, tree crowns).
#pragma once

#include <cstddef>

#include "csf.h"

namespace agrimap::uav {

struct TileOptions {
  std::size_t tile_points = 20'000'000;  // points per tile; 0: never tiled
  double overlap = 10.0;                 // [m] each tile is grown by this on every side
};

struct TiledCsfResult {
  csf::CsfResult csf;  // classes of every point, one cloth over the cloud (a tile's error)
  int tiles = 1;       // tiles run (1: untiled)
};

// As csf::run_csf, tile by tile when the cloud has more than tile_points points. Progress
// runs over all tiles' iterations; an empty tile is skipped.
TiledCsfResult run_csf_tiled(const csf::PointView& points, const csf::CsfOptions& options,
                             const TileOptions& tiles, const csf::CsfProgress& progress = {});

}  // namespace agrimap::uav
