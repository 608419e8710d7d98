#pragma once
// Summary statistics of a response over a study's points (Monte-Carlo scatter above all).
#include <cstddef>
#include <vector>

namespace sim::study {

struct Statistics {
  size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;    // sample standard deviation (n - 1); 0 for one value
  double min = 0.0, max = 0.0;
  double q05 = 0.0, q95 = 0.0;  // quantiles, linear between order statistics (Hyndman-Fan 7, R's default)
};

// Of at least one value.
Statistics statistics_of(std::vector<double> values);

// The p-quantile of sorted values (Hyndman-Fan type 7).
double quantile(const std::vector<double>& sorted, double p);

}  // namespace sim::study
