#include "csf.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace agrimap::csf {
namespace {

constexpr double kGravity = 0.2;   // CSF's acceleration [m/s^2] of the cloth particles
constexpr double kDamping = 0.01;  // CSF's velocity damping per step
constexpr double kStep = 0.3;      // share of a height difference one constraint pass removes

// The cloth in inverted heights (z' = -z), with CSF's intersection heights: per particle the
// highest inverted point among those nearest to it.
struct Sim {
  int w = 0, h = 0;
  std::vector<double> pos, old, ihv;
  std::vector<std::uint8_t> movable;
};

// Moves a pair of particles towards each other as `rigidness` passes of kStep would (CSF's
// singleMove / doubleMove tables are these closed forms).
void satisfy(Sim& s, std::size_t a, std::size_t b, double single, double twice) {
  const bool ma = s.movable[a], mb = s.movable[b];
  if (!ma && !mb) return;
  const double d = s.pos[b] - s.pos[a];
  if (ma && mb) {
    s.pos[a] += d * twice;
    s.pos[b] -= d * twice;
  } else if (ma) {
    s.pos[a] += d * single;
  } else {
    s.pos[b] -= d * single;
  }
}

// One Verlet step under gravity, the internal constraints, then the largest height change.
double time_step(Sim& s, double accel, int rigidness) {
  const std::size_t n = s.pos.size();
  for (std::size_t p = 0; p < n; ++p) {
    if (!s.movable[p]) continue;
    const double next = s.pos[p] + (s.pos[p] - s.old[p]) * (1.0 - kDamping) - accel;
    s.old[p] = s.pos[p];
    s.pos[p] = next;
  }
  const double single = 1.0 - std::pow(1.0 - kStep, rigidness);
  const double twice = 0.5 * (1.0 - std::pow(1.0 - 2.0 * kStep, rigidness));
  // CSF lets every particle pull on each of its neighbours, so each edge is met twice.
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < s.h; ++j) {
      const std::size_t row = static_cast<std::size_t>(j) * s.w;
      for (int i = 0; i + 1 < s.w; ++i) satisfy(s, row + i, row + i + 1, single, twice);
    }
    for (int j = 0; j + 1 < s.h; ++j) {
      const std::size_t row = static_cast<std::size_t>(j) * s.w;
      for (int i = 0; i < s.w; ++i) satisfy(s, row + i, row + s.w + i, single, twice);
    }
  }
  double max_diff = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    if (s.movable[p]) max_diff = std::max(max_diff, std::abs(s.pos[p] - s.old[p]));
  }
  return max_diff;
}

// A particle that reached the terrain stays there.
void collide(Sim& s) {
  for (std::size_t p = 0; p < s.pos.size(); ++p) {
    if (s.movable[p] && s.pos[p] <= s.ihv[p]) {
      s.pos[p] = s.ihv[p];
      s.movable[p] = 0;
    }
  }
}

// Breadth-first spread over the 4-neighbours of the grid from the particles `seed` accepts:
// `take(p, q)` is called for a neighbour q of a reached particle p and returns whether q is
// reached too (and spreads further).
template <class Seed, class Take>
void spread(const Sim& s, Seed seed, Take take) {
  std::deque<std::size_t> queue;
  for (std::size_t p = 0; p < s.ihv.size(); ++p) {
    if (seed(p)) queue.push_back(p);
  }
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const std::size_t p = queue.front();
    queue.pop_front();
    const int i = static_cast<int>(p % s.w), j = static_cast<int>(p / s.w);
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= s.w || b >= s.h) continue;
      const std::size_t q = static_cast<std::size_t>(b) * s.w + a;
      if (take(p, q)) queue.push_back(q);
    }
  }
}

// Particles without points take the intersection height of the nearest one with points
// (breadth-first over the grid; CSF searches along scan lines).
void fill_empty(Sim& s) {
  spread(
      s, [&](std::size_t p) { return std::isfinite(s.ihv[p]); },
      [&](std::size_t p, std::size_t q) {
        if (std::isfinite(s.ihv[q])) return false;
        s.ihv[q] = s.ihv[p];
        return true;
      });
}

// Slope post-processing: movable particles next to settled ones whose terrain lies within
// `limit` of the settled particle's height are put onto it, spreading outwards.
void smooth_slopes(Sim& s, double limit) {
  spread(
      s, [&](std::size_t p) { return !s.movable[p]; },
      [&](std::size_t p, std::size_t q) {
        if (!s.movable[q] || std::abs(s.ihv[q] - s.pos[p]) >= limit) return false;
        s.pos[q] = s.ihv[q];
        s.movable[q] = 0;
        return true;
      });
}

bool finite(const float* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

}  // namespace

double Cloth::height_at(double x, double y) const {
  if (z.empty()) return 0.0;
  const double u = std::clamp((x - x0) / resolution, 0.0, static_cast<double>(width - 1));
  const double v = std::clamp((y - y0) / resolution, 0.0, static_cast<double>(height - 1));
  const int i = std::min(static_cast<int>(u), std::max(width - 2, 0));
  const int j = std::min(static_cast<int>(v), std::max(height - 2, 0));
  const int i1 = std::min(i + 1, width - 1), j1 = std::min(j + 1, height - 1);
  const double fu = u - i, fv = v - j;
  auto at = [&](int a, int b) {
    return static_cast<double>(z[static_cast<std::size_t>(b) * width + a]);
  };
  return (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i1, j)) +
         fv * ((1 - fu) * at(i, j1) + fu * at(i1, j1));
}

std::string validate(const CsfOptions& o) {
  if (!(o.cloth_resolution > 0.0)) return "cloth_resolution must be > 0 m";
  if (o.rigidness < 1 || o.rigidness > 3) return "rigidness must be 1, 2 or 3";
  if (!(o.time_step > 0.0)) return "time_step must be > 0 s";
  if (o.iterations < 1) return "iterations must be >= 1";
  if (!(o.class_threshold > 0.0)) return "class_threshold must be > 0 m";
  return {};
}

CsfResult run_csf(const PointView& points, const CsfOptions& o, const CsfProgress& progress) {
  CsfResult r;
  r.ground.assign(points.count, 0);
  if (r.error = validate(o); !r.error.empty()) return r;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t k = 0; k < points.count; ++k) {
    const float* p = points.at(k);
    if (!finite(p)) {
      ++r.skipped;
      continue;
    }
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], double(p[a])), hi[a] = std::max(hi[a], double(p[a]));
  }
  if (r.skipped == points.count) {
    r.error = points.count ? "no point has finite coordinates" : "the cloud has no points";
    return r;
  }
  if (r.skipped)
    r.warnings.push_back(std::to_string(r.skipped) +
                         " points with non-finite coordinates left out");
  const double res = o.cloth_resolution;
  const double span_x = (hi[0] - lo[0]) / res, span_y = (hi[1] - lo[1]) / res;
  if (span_x * span_y > 4e8) {
    r.error = "the cloth would have more than 4e8 particles: raise cloth_resolution";
    return r;
  }
  Cloth& c = r.cloth;
  c.resolution = res;
  c.x0 = lo[0] - res;
  c.y0 = lo[1] - res;
  c.width = static_cast<int>(std::ceil(span_x)) + 3;
  c.height = static_cast<int>(std::ceil(span_y)) + 3;
  Sim s;
  s.w = c.width;
  s.h = c.height;
  const std::size_t n = static_cast<std::size_t>(s.w) * s.h;
  s.ihv.assign(n, -std::numeric_limits<double>::infinity());
  auto particle = [&](const float* p) {
    const int i = static_cast<int>(std::lround((p[0] - c.x0) / res));
    const int j = static_cast<int>(std::lround((p[1] - c.y0) / res));
    return static_cast<std::size_t>(j) * s.w + i;
  };
  for (std::size_t k = 0; k < points.count; ++k) {
    const float* p = points.at(k);
    if (!finite(p)) continue;
    double& v = s.ihv[particle(p)];
    v = std::max(v, -double(p[2]));
  }
  fill_empty(s);
  s.pos.assign(n, -lo[2] + 0.05);  // just above the highest inverted point
  s.old = s.pos;
  s.movable.assign(n, 1);
  // CSF scales the gravity force by dt^2 and the Verlet step scales the acceleration by dt^2
  // again: the displacement per step is g dt^4 (0.036 m at dt = 0.65 s).
  const double accel = kGravity * std::pow(o.time_step, 4);
  const double stop = o.class_threshold / 100.0;  // CSF's convergence limit
  for (int it = 0; it < o.iterations; ++it) {
    if (progress && !progress(it, o.iterations)) {
      r.cancelled = true;
      r.ground.clear();
      return r;
    }
    r.max_change = time_step(s, accel, o.rigidness);
    collide(s);
    r.iterations = it + 1;
    if (r.max_change < stop && r.max_change != 0.0) r.converged = true;
    if (std::none_of(s.movable.begin(), s.movable.end(), [](std::uint8_t m) { return m; })) {
      r.converged = true;  // every particle settled
    }
    if (r.converged) break;
  }
  if (o.slope_smooth) smooth_slopes(s, o.class_threshold);
  c.z.resize(n);
  for (std::size_t p = 0; p < n; ++p) c.z[p] = static_cast<float>(-s.pos[p]);
  for (std::size_t k = 0; k < points.count; ++k) {
    const float* p = points.at(k);
    if (!finite(p)) continue;
    if (std::abs(p[2] - c.height_at(p[0], p[1])) < o.class_threshold) {
      r.ground[k] = 1;
      ++r.ground_count;
    }
  }
  return r;
}

}  // namespace agrimap::csf
