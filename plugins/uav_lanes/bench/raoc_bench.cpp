// Table 4 of the UAV paper: mean and standard deviation of the per-path rAoC (formulas 4-5)
// of N random routes on a lane graph (Dijkstra between two random nodes, as the paper's
// "randomly generated paths in the topological map"), of the computed lanes and of the
// reference centre lanes, for each tool width. Prints one JSON object.
//   uav_raoc_bench GRAPH.geojson LANES.geojson REF.geojson LABELS.tif [N=500] [SEED=1]
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <random>
#include <string>

#include "eval/path_metrics.h"
#include "io/geo/geojson.h"
#include "io/grid/geotiff_reader.h"
#include "model/lane_route.h"

namespace {

using agrimap::eval::Polyline;
constexpr double kWidths[] = {1.5, 2.5, 4.5};  // [m] the paper's tool widths

// Per-path rAoC [%] of `paths` at each tool width: {"1.5": {mean, std, paths}, ...}.
nlohmann::json raoc_of(const std::vector<Polyline>& paths, const agrimap::eval::BinaryMask& mask) {
  nlohmann::json out;
  for (double w : kWidths) {
    std::vector<double> v;
    for (const auto& p : paths) {
      auto r = agrimap::eval::compute_raoc({p}, w, mask);
      if (r.ok()) v.push_back(100.0 * r->raoc);
    }
    const auto s = agrimap::eval::compute_statistics(v);
    char key[16];
    std::snprintf(key, sizeof key, "%.1f", w);
    out[key] = {{"mean", s.mean}, {"std", s.std}, {"paths", s.count}};
  }
  return out;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "uav_raoc_bench: %s\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    return fail(
        "usage: uav_raoc_bench GRAPH.geojson LANES.geojson REF.geojson LABELS.tif [N] [SEED]");
  }
  const int n = argc > 5 ? std::stoi(argv[5]) : 500;
  const unsigned seed = argc > 6 ? static_cast<unsigned>(std::stoul(argv[6])) : 1u;
  auto graph = agrimap::io::read_lane_graph_geojson(argv[1]);
  if (!graph.ok()) return fail(graph.error());
  auto lanes = agrimap::io::read_geojson_parts(argv[2], "line");
  if (!lanes.ok()) return fail(lanes.error());
  auto ref = agrimap::io::read_geojson_parts(argv[3], "line");
  if (!ref.ok()) return fail(ref.error());
  auto raster = agrimap::io::read_byte_raster(argv[4]);
  if (!raster.ok()) return fail(raster.error());
  const auto mask = agrimap::eval::non_drivable_mask(
      agrimap::eval::LabelRaster{raster->geometry, std::move(raster->values)});

  const auto nodes = graph->nodes();
  if (nodes.size() < 2) return fail(std::string(argv[1]) + ": fewer than two nodes");
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, nodes.size() - 1);
  std::vector<Polyline> random;
  int failed = 0;
  for (int tries = 0; static_cast<int>(random.size()) < n && tries < 4 * n; ++tries) {
    const std::size_t a = pick(rng), b = pick(rng);
    if (a == b) continue;
    auto route = agrimap::plan_lane_route(*graph, nodes[a].position, nodes[b].position);
    if (!route.ok() || route->polyline.size() < 2) {
      ++failed;
      continue;
    }
    random.push_back(route->polyline);
  }
  nlohmann::json out = {{"graph", argv[1]},
                        {"random_routes", random.size()},
                        {"random_failed", failed},
                        {"seed", seed},
                        {"random", raoc_of(random, mask)},
                        {"lanes", raoc_of(*lanes, mask)},
                        {"reference", raoc_of(*ref, mask)}};
  std::cout << out.dump(2) << "\n";
  return 0;
}
