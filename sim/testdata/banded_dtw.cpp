#include "sim/testdata/banded_dtw.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace sim {

namespace {

enum Step : unsigned char { kStart, kUp, kLeft, kDiagonal };

// One band row of accumulated cost: row i holds columns i − radius .. i + radius at positions
// 0 .. width − 1, stored from index 1 so that positions −1 and width read as +inf and no cell
// tests whether its neighbours exist.
class BandRow {
 public:
  explicit BandRow(long width) : cells_(static_cast<std::size_t>(width + 2), kInf) {}
  double& operator[](long k) { return cells_[static_cast<std::size_t>(k + 1)]; }
  double operator[](long k) const { return cells_[static_cast<std::size_t>(k + 1)]; }
  static constexpr double kInf = std::numeric_limits<double>::infinity();

 private:
  std::vector<double> cells_;
};

// T padded with +inf on both sides: position k of row i reads column j = k + i − radius, and a
// column outside 0 .. n − 1 then costs +inf, so every row runs over all its positions alike.
std::vector<double> padded(const std::vector<double>& t, long radius) {
  std::vector<double> out(t.size() + static_cast<std::size_t>(2 * radius), BandRow::kInf);
  std::copy(t.begin(), t.end(), out.begin() + radius);
  return out;
}

double cell_cost(double c_i, const double* t_row, long k, const BandRow& above, const BandRow& here) {
  const double d = c_i - t_row[k];
  // (i−1, j) is position k + 1 of the row above, (i−1, j−1) position k, (i, j−1) position k − 1 here.
  return d * d + std::min(std::min(above[k + 1], above[k]), here[k - 1]);
}

void record_steps(long width, const BandRow& above, const BandRow& here, unsigned char* steps) {
  for (long k = 0; k < width; ++k) {
    const double up = above[k + 1], left = here[k - 1], diagonal = above[k];
    steps[k] = (up <= left && up <= diagonal) ? kUp : (left <= diagonal ? kLeft : kDiagonal);
  }
}

// Rows are advanced kRows at a time as a wavefront, row r of the block kRows − r positions
// behind row 0 of it: each cell waits on its left neighbour, so one row is a chain of dependent
// additions, and kRows rows are kRows chains the processor runs side by side. Same cells, same
// operations, same results as row by row.
constexpr long kRows = 4;

class BandedDtw {
 public:
  BandedDtw(const std::vector<double>& c, const std::vector<double>& t, long radius)
      : c_(c), n_(static_cast<long>(c.size())), radius_(radius), width_(2 * radius + 1), t_(padded(t, radius)),
        steps_(static_cast<std::size_t>(n_ * width_), kStart) {
    for (long r = 0; r <= kRows; ++r) rows_.emplace_back(width_);
  }

  const std::vector<unsigned char>& steps() {
    first_row();
    long i = 1;
    for (; i + kRows <= n_; i += kRows) block(i);
    for (; i < n_; ++i) single(i);
    return steps_;
  }

 private:
  const double* t_row(long i) const { return t_.data() + i; }  // t_row(i)[k] is column k + i − radius, padded
  unsigned char* steps_row(long i) { return steps_.data() + i * width_; }

  // Row 0: the path's start (0, 0) costs its own cost; the rest of the row steps left only.
  void first_row() {
    BandRow& row = rows_[0];
    for (long k = 0; k < width_; ++k) row[k] = BandRow::kInf;
    const double d = c_[0] - t_[static_cast<std::size_t>(radius_)];
    row[radius_] = d * d;
    for (long k = radius_ + 1; k < width_; ++k) {
      const double e = c_[0] - t_row(0)[k];
      row[k] = e * e + row[k - 1];
    }
    for (long k = radius_ + 1; k < width_; ++k) steps_row(0)[k] = kLeft;
  }

  void single(long i) {
    const BandRow& above = rows_[0];
    BandRow& here = rows_[1];
    for (long k = 0; k < width_; ++k) here[k] = cell_cost(c_[static_cast<std::size_t>(i)], t_row(i), k, above, here);
    record_steps(width_, above, here, steps_row(i));
    std::swap(rows_[0], rows_[1]);
  }

  // Rows i .. i + kRows − 1 into rows_[1 .. kRows], rows_[0] holding row i − 1. Each row's left
  // neighbour stays in a register (`left`), not a store and reload, which would lengthen the chain.
  void block(long i) {
    double* row[kRows + 1];
    const double* t_rows[kRows];
    double c_rows[kRows], left[kRows];
    for (long r = 0; r <= kRows; ++r) row[r] = &rows_[static_cast<std::size_t>(r)][0];
    for (long r = 0; r < kRows; ++r)
      t_rows[r] = t_row(i + r), c_rows[r] = c_[static_cast<std::size_t>(i + r)], left[r] = BandRow::kInf;
    for (long front = 0; front < width_ + kRows - 1; ++front)
      for (long r = 0; r < kRows; ++r) {
        const long k = front - r;
        if (k < 0 || k >= width_) continue;
        const double d = c_rows[r] - t_rows[r][k];
        // row[r] is the row above row r + 1: its position k + 1 was done earlier in this front.
        left[r] = d * d + std::min(std::min(row[r][k + 1], row[r][k]), left[r]);
        row[r + 1][k] = left[r];
      }
    for (long r = 0; r < kRows; ++r)
      record_steps(width_, rows_[static_cast<std::size_t>(r)], rows_[static_cast<std::size_t>(r + 1)], steps_row(i + r));
    std::swap(rows_[0], rows_[static_cast<std::size_t>(kRows)]);
  }

  const std::vector<double>& c_;
  long n_, radius_, width_;
  std::vector<double> t_;
  std::vector<unsigned char> steps_;
  std::vector<BandRow> rows_;
};

}  // namespace

double warped_magnitude_error(const std::vector<double>& c, const std::vector<double>& t, double band) {
  const long n = static_cast<long>(c.size());
  const long radius = std::max<long>(0, static_cast<long>(std::ceil(band * static_cast<double>(n))) - 1);
  const long width = 2 * radius + 1;
  BandedDtw dtw(c, t, radius);
  const std::vector<unsigned char>& steps = dtw.steps();
  double num = 0.0, den = 0.0;
  long i = n - 1, j = n - 1;
  while (true) {
    num += std::abs(c[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(j)]);
    den += std::abs(t[static_cast<std::size_t>(j)]);
    if (i == 0 && j == 0) break;
    const unsigned char step = steps[static_cast<std::size_t>(i * width + (j - i + radius))];
    if (step == kUp) --i;
    else if (step == kLeft) --j;
    else --i, --j;
  }
  if (den == 0.0) return num == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return num / den;
}

}  // namespace sim
