#include "ground_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace agrimap::uav {
namespace {

bool finite(const float* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Cloth particles no tile reached (a tile without points) take the last height along their
// row, else the next one; a cloth without any height stays NaN.
void fill_gaps(csf::Cloth& c) {
  for (int j = 0; j < c.height; ++j) {
    float* row = c.z.data() + static_cast<std::size_t>(j) * c.width;
    float last = std::numeric_limits<float>::quiet_NaN();
    for (int pass = 0; pass < 2; ++pass) {
      for (int k = 0; k < c.width; ++k) {
        const int i = pass == 0 ? k : c.width - 1 - k;
        if (std::isnan(row[i])) {
          row[i] = last;
        } else {
          last = row[i];
        }
      }
    }
  }
}

}  // namespace

TiledCsfResult run_csf_tiled(const csf::PointView& points, const csf::CsfOptions& o,
                             const TileOptions& t, const csf::CsfProgress& progress) {
  TiledCsfResult out;
  if (t.tile_points == 0 || points.count <= t.tile_points) {
    out.csf = csf::run_csf(points, o, progress);
    return out;
  }
  csf::CsfResult& r = out.csf;
  r.ground.assign(points.count, 0);
  auto fail = [&](const std::string& error) {
    r.error = error;
    return out;
  };
  if (const std::string bad = csf::validate(o); !bad.empty()) return fail(bad);
  if (!(t.overlap >= 0)) return fail("tile_overlap must be >= 0 m");
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::size_t k = 0; k < points.count; ++k) {
    const float* p = points.at(k);
    if (!finite(p)) continue;
    for (int a = 0; a < 2; ++a)
      lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a]));
  }
  if (lo[0] > hi[0]) return fail("no point has finite coordinates");
  // Square tiles of about tile_points points each (by area), kx x ky of them.
  const double w = std::max(hi[0] - lo[0], 1e-6), h = std::max(hi[1] - lo[1], 1e-6);
  const double tiles = std::ceil(static_cast<double>(points.count) / t.tile_points);
  const double side = std::sqrt(w * h / tiles);
  const int kx = std::max(1, static_cast<int>(std::ceil(w / side)));
  const int ky = std::max(1, static_cast<int>(std::ceil(h / side)));
  const double tw = w / kx, th = h / ky;
  auto tile_of = [&](double x, double y) {
    const int a = std::clamp(static_cast<int>(std::floor((x - lo[0]) / tw)), 0, kx - 1);
    const int b = std::clamp(static_cast<int>(std::floor((y - lo[1]) / th)), 0, ky - 1);
    return b * kx + a;
  };
  // One cloth over the cloud, as run_csf would lay it out.
  csf::Cloth& c = r.cloth;
  c.resolution = o.cloth_resolution;
  c.x0 = lo[0] - c.resolution, c.y0 = lo[1] - c.resolution;
  const double cw = std::ceil(w / c.resolution) + 3, ch = std::ceil(h / c.resolution) + 3;
  if (cw * ch > 4e8) {
    return fail("the cloth would have more than 4e8 particles: raise cloth_resolution");
  }
  c.width = static_cast<int>(cw), c.height = static_cast<int>(ch);
  c.z.assign(static_cast<std::size_t>(c.width) * c.height, std::numeric_limits<float>::quiet_NaN());
  out.tiles = 0;
  r.converged = true;
  std::vector<float> xyz;
  std::vector<std::size_t> index;
  for (int tile = 0; tile < kx * ky; ++tile) {
    const double x0 = lo[0] + (tile % kx) * tw - t.overlap, x1 = x0 + tw + 2 * t.overlap;
    const double y0 = lo[1] + (tile / kx) * th - t.overlap, y1 = y0 + th + 2 * t.overlap;
    xyz.clear(), index.clear();
    for (std::size_t k = 0; k < points.count; ++k) {
      const float* p = points.at(k);
      if (!finite(p) || p[0] < x0 || p[0] > x1 || p[1] < y0 || p[1] > y1) continue;
      xyz.insert(xyz.end(), p, p + 3);
      index.push_back(k);
    }
    if (index.empty()) continue;
    ++out.tiles;
    const int done = tile;
    auto tile_progress = [&](int it, int total) {
      return !progress || progress(done * total + it, kx * ky * total);
    };
    const csf::CsfResult part =
        csf::run_csf({xyz.data(), index.size(), 3 * sizeof(float)}, o, tile_progress);
    if (part.cancelled) {
      r.cancelled = true;
      r.ground.clear();
      return out;
    }
    if (!part.ok()) return fail("tile " + std::to_string(tile) + ": " + part.error);
    r.iterations = std::max(r.iterations, part.iterations);
    r.converged = r.converged && part.converged;
    r.max_change = std::max(r.max_change, part.max_change);
    for (std::size_t m = 0; m < index.size(); ++m) {
      const float* p = points.at(index[m]);
      if (tile_of(p[0], p[1]) == tile) r.ground[index[m]] = part.ground[m];
    }
    for (int j = 0; j < c.height; ++j) {
      for (int i = 0; i < c.width; ++i) {
        const double x = c.x0 + i * c.resolution, y = c.y0 + j * c.resolution;
        if (tile_of(x, y) == tile) {
          c.z[static_cast<std::size_t>(j) * c.width + i] =
              static_cast<float>(part.cloth.height_at(x, y));
        }
      }
    }
  }
  fill_gaps(c);
  for (std::size_t k = 0; k < points.count; ++k) {
    if (!finite(points.at(k))) ++r.skipped;
    r.ground_count += r.ground[k];
  }
  if (r.skipped) {
    r.warnings.push_back(std::to_string(r.skipped) +
                         " points with non-finite coordinates left out");
  }
  return out;
}

}  // namespace agrimap::uav
