// Summary statistics of a list of errors, as evo reports them (population std, median of the
// sorted values, the average of the two middle values for an even count).
#pragma once

#include <cstddef>
#include <vector>

namespace agrimap::eval {

// Statistics of one error series, in the series' unit ([m], [deg], ...). All zero when empty.
struct Statistics {
  double max = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double rmse = 0.0;  // sqrt(mean of squares)
  double std = 0.0;   // population standard deviation (divides by count)
  double min = 0.0;
  std::size_t count = 0;
};

// Statistics of `values`; NaN-free input expected.
Statistics compute_statistics(const std::vector<double>& values);

}  // namespace agrimap::eval
