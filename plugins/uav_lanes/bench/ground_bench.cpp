// CSF's ground class against a labelled LAS file's class 2 (precision, recall, accuracy, time),
// one parameter at a time around a base, beside a grid-minimum baseline (a point is ground
// when it lies within `h` of the lowest point of its cell). Prints Markdown table rows.
//   uav_ground_bench FILE.las [UNIT_M=1] [CLOTH_M=2] [SKIP_CLASS=-1]
// UNIT_M: metres per unit for a file without a CRS (agrimap converts a known foot CRS itself);
// SKIP_CLASS: a class left out of the scores (12, overlap, names no surface).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "csf.h"
#include "io/las/las_reader.h"

namespace {

using agrimap::csf::CsfOptions;

struct Score {
  double precision = 0, recall = 0, accuracy = 0;
};

int skip_class = -1;  // left out of the scores

Score score(const std::vector<std::uint8_t>& ground, const std::vector<std::uint8_t>& cls) {
  double tp = 0, fp = 0, fn = 0, tn = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    if (cls[i] == skip_class) continue;
    const bool truth = cls[i] == 2;
    tp += ground[i] && truth, fp += ground[i] && !truth;
    fn += !ground[i] && truth, tn += !ground[i] && !truth;
  }
  return {tp + fp > 0 ? tp / (tp + fp) : 0.0, tp + fn > 0 ? tp / (tp + fn) : 0.0,
          (tp + tn) / std::max(1.0, tp + fp + fn + tn)};
}

// Grid minimum: ground when z - (lowest z of the cell) <= h [m].
std::vector<std::uint8_t> grid_minimum(const std::vector<float>& xyz, double cell, double h) {
  std::unordered_map<long long, float> low;
  auto key = [&](std::size_t i) {
    const long long cx = static_cast<long long>(std::floor(xyz[3 * i] / cell));
    const long long cy = static_cast<long long>(std::floor(xyz[3 * i + 1] / cell));
    return cx * 1000003LL + cy;
  };
  const std::size_t n = xyz.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    auto [it, fresh] = low.emplace(key(i), xyz[3 * i + 2]);
    if (!fresh) it->second = std::min(it->second, xyz[3 * i + 2]);
  }
  std::vector<std::uint8_t> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = xyz[3 * i + 2] - low[key(i)] <= h;
  return g;
}

void row(const char* name, const std::string& value, const Score& s, double ms,
         const std::string& note) {
  std::printf("| %s | %s | %.3f | %.3f | %.3f | %.0f | %s |\n", name, value.c_str(), s.precision,
              s.recall, s.accuracy, ms, note.c_str());
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: uav_ground_bench FILE.las [UNIT_M] [CLOTH_M] [SKIP_CLASS]\n");
    return 2;
  }
  const double unit = argc > 2 ? std::stod(argv[2]) : 1.0;
  const double cloth = argc > 3 ? std::stod(argv[3]) : 2.0;
  skip_class = argc > 4 ? std::stoi(argv[4]) : -1;
  auto las = agrimap::io::read_las(argv[1]);
  if (!las.ok()) {
    std::fprintf(stderr, "uav_ground_bench: %s\n", las.error().c_str());
    return 2;
  }
  std::vector<float> xyz;  // [m]
  for (const auto& p : las->frame.cloud->points) {
    for (float v : {p.x, p.y, p.z}) xyz.push_back(static_cast<float>(v * unit));
  }
  const auto& cls = las->frame.labels;
  const agrimap::csf::PointView view{xyz.data(), xyz.size() / 3, 3 * sizeof(float)};
  auto run = [&](const char* name, const std::string& value, const CsfOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = agrimap::csf::run_csf(view, o);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r.ok()) return std::printf("| %s | %s | %s |\n", name, value.c_str(), r.error.c_str()), 0;
    const std::string note =
        std::to_string(r.cloth.width) + " x " + std::to_string(r.cloth.height) + " particles, " +
        std::to_string(r.iterations) + " iterations" + (r.converged ? "" : ", not settled");
    row(name, value, score(r.ground, cls), ms, note);
    return 0;
  };
  CsfOptions base;
  base.cloth_resolution = cloth;
  run("CSF base", "cloth " + num(cloth) + " m, rigidness 3, threshold 0.5 m", base);
  for (double c : {0.5 * cloth, 2 * cloth, 4 * cloth}) {
    CsfOptions o = base;
    o.cloth_resolution = c;
    run("cloth_resolution", num(c) + " m", o);
  }
  for (int k : {1, 2}) {
    CsfOptions o = base;
    o.rigidness = k;
    run("rigidness", std::to_string(k), o);
  }
  for (double t : {0.25, 1.0, 2.0}) {
    CsfOptions o = base;
    o.class_threshold = t;
    run("class_threshold", num(t) + " m", o);
  }
  for (double cell : {2.0, 5.0, 10.0, 20.0}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto g = grid_minimum(xyz, cell, 0.5);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    row("grid minimum", "cell " + num(cell) + " m, h 0.5 m", score(g, cls), ms, "");
  }
  return 0;
}
