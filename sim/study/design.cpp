#include "sim/study/design.h"

#include <charconv>
#include <cstdlib>
#include <numeric>

#include "sim/study/certification_matrix.h"

namespace sim::study {
namespace {

// The number a level starts with when the rest is a unit or nothing ("80 kg" -> 80).
std::optional<double> leading_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  while (*end == ' ') ++end;
  if (*end != '\0' && !std::isalpha(static_cast<unsigned char>(*end))) return std::nullopt;
  return x;
}

// The point of one level per factor (nullopt: the deck's own value).
Point from_levels(const StudySpec& s, const std::vector<std::optional<size_t>>& index) {
  Point p;
  for (size_t j = 0; j < s.factors.size(); ++j) {
    const Factor& f = s.factors[j];
    const std::optional<std::string> v = index[j] ? std::optional(f.levels[*index[j]]) : std::nullopt;
    p.values.push_back(v);
    p.numbers.push_back(v ? leading_number(*v) : std::nullopt);
    p.labels.push_back(!v ? "" : f.labels.empty() ? *v : f.labels[*index[j]]);
  }
  return p;
}

Point from_numbers(const std::vector<double>& numbers) {
  Point p;
  for (double x : numbers) p.values.push_back(format_number(x)), p.numbers.push_back(x), p.labels.push_back(format_number(x));
  return p;
}

std::vector<size_t> level_counts(const StudySpec& s) {
  std::vector<size_t> counts;
  for (const Factor& f : s.factors) counts.push_back(f.levels.size());
  return counts;
}

// Coded or unit-interval coordinates -> the factors' ranges.
std::vector<Point> in_ranges(const StudySpec& s, const std::vector<std::vector<double>>& unit, bool coded) {
  std::vector<Point> points;
  for (const std::vector<double>& u : unit) {
    std::vector<double> x;
    for (size_t j = 0; j < u.size(); ++j) {
      const auto [lo, hi] = *s.factors[j].range;
      const double t = coded ? 0.5 * (u[j] + 1.0) : u[j];
      x.push_back(t == 1.0 ? hi : lo + t * (hi - lo));
    }
    points.push_back(from_numbers(x));
  }
  return points;
}

// Each test the rule requires (its factors first), crossed with every combination of the study's
// own factors' levels, test by test.
std::vector<Point> matrix_points(const StudySpec& s) {
  const std::vector<size_t> counts = level_counts(s);
  const size_t r = s.design.rule_factors;
  std::vector<Point> points;
  for (const auto& test : rule_cases(s.design.rule))
    for (const std::vector<size_t>& own : full_factorial(std::vector<size_t>(counts.begin() + r, counts.end()))) {
      std::vector<std::optional<size_t>> index = test;
      index.insert(index.end(), own.begin(), own.end());
      points.push_back(from_levels(s, index));
    }
  return points;
}

}  // namespace

std::string format_number(double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

std::vector<std::vector<size_t>> full_factorial(const std::vector<size_t>& level_counts) {
  size_t total = 1;
  for (size_t n : level_counts) total *= n;
  std::vector<std::vector<size_t>> out;
  for (size_t i = 0; i < total; ++i) {
    std::vector<size_t> index(level_counts.size());
    size_t rest = i;
    for (size_t j = level_counts.size(); j-- > 0;) index[j] = rest % level_counts[j], rest /= level_counts[j];
    out.push_back(index);
  }
  return out;
}

std::vector<std::vector<std::optional<size_t>>> one_at_a_time(const std::vector<size_t>& level_counts) {
  std::vector<std::vector<std::optional<size_t>>> out(1, std::vector<std::optional<size_t>>(level_counts.size()));
  for (size_t j = 0; j < level_counts.size(); ++j)
    for (size_t level = 0; level < level_counts[j]; ++level) {
      out.push_back(std::vector<std::optional<size_t>>(level_counts.size()));
      out.back()[j] = level;
    }
  return out;
}

std::vector<std::vector<double>> latin_hypercube(size_t factors, size_t points, SeededRandom& random) {
  std::vector<std::vector<double>> out(points, std::vector<double>(factors));
  for (size_t j = 0; j < factors; ++j) {
    std::vector<size_t> strata(points);
    std::iota(strata.begin(), strata.end(), size_t{0});
    for (size_t i = points; i > 1; --i) std::swap(strata[i - 1], strata[random.below(i)]);  // Fisher-Yates
    for (size_t i = 0; i < points; ++i)
      out[i][j] = (static_cast<double>(strata[i]) + random.uniform()) / static_cast<double>(points);
  }
  return out;
}

std::vector<std::vector<double>> central_composite(size_t factors) {
  std::vector<std::vector<double>> out;
  for (const std::vector<size_t>& corner : full_factorial(std::vector<size_t>(factors, 2))) {
    std::vector<double> x;
    for (size_t level : corner) x.push_back(level == 0 ? -1.0 : 1.0);
    out.push_back(x);
  }
  for (size_t j = 0; j < factors; ++j)
    for (double side : {-1.0, 1.0}) {
      out.emplace_back(factors, 0.0);
      out.back()[j] = side;
    }
  out.emplace_back(factors, 0.0);
  return out;
}

std::vector<std::vector<double>> monte_carlo(const std::vector<Distribution>& distributions, size_t points,
                                             SeededRandom& random) {
  std::vector<std::vector<double>> out(points);
  for (std::vector<double>& x : out)
    for (const Distribution& d : distributions)
      x.push_back(d.kind == Distribution::Kind::Normal ? d.a + d.b * random.normal()
                                                       : d.a + (d.b - d.a) * random.uniform());
  return out;
}

std::vector<Point> design_points(const StudySpec& s) {
  std::vector<Point> points;
  SeededRandom random(s.design.seed);
  const size_t k = s.factors.size(), n = static_cast<size_t>(s.design.points);
  switch (s.design.type) {
    case DesignType::FullFactorial:
      for (const std::vector<size_t>& index : full_factorial(level_counts(s)))
        points.push_back(from_levels(s, std::vector<std::optional<size_t>>(index.begin(), index.end())));
      return points;
    case DesignType::OneAtATime:
      for (const auto& index : one_at_a_time(level_counts(s))) points.push_back(from_levels(s, index));
      return points;
    case DesignType::CertificationMatrix: return matrix_points(s);
    case DesignType::LatinHypercube: return in_ranges(s, latin_hypercube(k, n, random), false);
    case DesignType::CentralComposite: return in_ranges(s, central_composite(k), true);
    case DesignType::MonteCarlo: {
      std::vector<Distribution> d;
      for (const Factor& f : s.factors) d.push_back(*f.distribution);
      for (const std::vector<double>& x : monte_carlo(d, n, random)) points.push_back(from_numbers(x));
      return points;
    }
  }
  return points;
}

}  // namespace sim::study
