#include "eval/statistics.h"

#include <algorithm>
#include <cmath>

namespace agrimap::eval {

Statistics compute_statistics(const std::vector<double>& values) {
  Statistics s;
  s.count = values.size();
  if (values.empty()) return s;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  s.min = sorted.front();
  s.max = sorted.back();
  s.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  double sum = 0.0, sum_sq = 0.0;
  for (const double v : sorted) {
    sum += v;
    sum_sq += v * v;
  }
  s.mean = sum / static_cast<double>(n);
  s.rmse = std::sqrt(sum_sq / static_cast<double>(n));
  double var = 0.0;
  for (const double v : sorted) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / static_cast<double>(n));
  return s;
}

}  // namespace agrimap::eval
