#include "particles/ldlt5.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace geo::particles {

namespace {

constexpr int kN = 5;

}  // namespace

// Every loop fully unrolled (#pragma GCC unroll): -45 % instructions of the factorisation.
bool Ldlt5::factor(const Mat5& K) {
  double* a = a_;
  auto at = [a](int i, int j) -> double& { return a[j * kN + i]; };
#pragma GCC unroll 5
  for (int j = 0; j < kN; ++j)
#pragma GCC unroll 5
    for (int i = j; i < kN; ++i) at(i, j) = K(i, j);
  double temp[kN];
#pragma GCC unroll 5
  for (int k = 0; k < kN; ++k) {
    // The largest |diagonal| of the trailing block (the first one on ties).
    int p = k;
    double best = std::abs(at(k, k));
#pragma GCC unroll 5
    for (int i = k + 1; i < kN; ++i) {
      const double v = std::abs(at(i, i));
      if (v > best) {
        best = v;
        p = i;
      }
    }
    t_[k] = p;
    if (p != k) {  // swap rows/columns k and p within the lower triangle
#pragma GCC unroll 5
      for (int j = 0; j < k; ++j) std::swap(at(k, j), at(p, j));
#pragma GCC unroll 5
      for (int i = p + 1; i < kN; ++i) std::swap(at(i, k), at(i, p));
      std::swap(at(k, k), at(p, p));
#pragma GCC unroll 5
      for (int i = k + 1; i < p; ++i) {
        const double tmp = at(i, k);
        at(i, k) = at(p, i);
        at(p, i) = tmp;
      }
    }
    const int rs = kN - k - 1;
    if (k > 0) {
#pragma GCC unroll 5
      for (int j = 0; j < k; ++j) temp[j] = at(j, j) * at(k, j);
      double dot = at(k, 0) * temp[0];  // Eigen's inner product: sequential from the first term
#pragma GCC unroll 5
      for (int j = 1; j < k; ++j) dot += at(k, j) * temp[j];
      at(k, k) -= dot;
      if (rs == 1) {
        // A single row: Eigen's GEMV falls back to a dot product (no leading zero).
        double s = at(k + 1, 0) * temp[0];
#pragma GCC unroll 5
        for (int j = 1; j < k; ++j) s += at(k + 1, j) * temp[j];
        at(k + 1, k) += -1.0 * s;
      } else {
#pragma GCC unroll 5
        for (int i = k + 1; i < kN; ++i) {
          double c = 0.0;  // the GEMV's accumulator starts at zero
#pragma GCC unroll 5
          for (int j = 0; j < k; ++j) c = c + at(i, j) * temp[j];
          at(i, k) = c * -1.0 + at(i, k);
        }
      }
    }
    const double akk = at(k, k);
    if (!(std::abs(akk) > 0.0)) return false;  // a zero (or NaN) pivot: Eigen's path
#pragma GCC unroll 5
    for (int i = k + 1; i < kN; ++i) at(i, k) /= akk;
  }
#pragma GCC unroll 5
  for (int j = 0; j < kN; ++j)
#pragma GCC unroll 5
    for (int i = j; i < kN; ++i)
      if (!std::isfinite(at(i, j))) return false;
  return true;
}

double Ldlt5::max_abs_l() const {
  double l = 0.0;
#pragma GCC unroll 5
  for (int j = 0; j < kN; ++j)
#pragma GCC unroll 5
    for (int i = j + 1; i < kN; ++i) l = std::max(l, std::abs(a_[j * kN + i]));
  return l;
}

double Ldlt5::inverse_norm1() const {
  const double* a = a_;
  auto L = [a](int i, int j) { return a[j * kN + i]; };
  // M = L^-1 (unit lower triangular), column by column.
  double m[kN][kN] = {};
#pragma GCC unroll 5
  for (int j = 0; j < kN; ++j) {
    m[j][j] = 1.0;
#pragma GCC unroll 5
    for (int i = j + 1; i < kN; ++i) {
      double s = L(i, j);
#pragma GCC unroll 5
      for (int k = j + 1; k < i; ++k) s += L(i, k) * m[k][j];
      m[i][j] = -s;
    }
  }
  // Z = M^T D^-1 M (symmetric): Z_ij = sum_{k >= max(i, j)} M_ki M_kj / d_k; column sums of |Z|.
  double inv_d[kN], col[kN] = {};
#pragma GCC unroll 5
  for (int k = 0; k < kN; ++k) inv_d[k] = 1.0 / a[k * 6];
#pragma GCC unroll 5
  for (int j = 0; j < kN; ++j) {
#pragma GCC unroll 5
    for (int i = j; i < kN; ++i) {
      double z = 0.0;
#pragma GCC unroll 5
      for (int k = i; k < kN; ++k) z += m[k][i] * m[k][j] * inv_d[k];
      col[j] += std::abs(z);
      if (i > j) col[i] += std::abs(z);
    }
  }
  double norm = col[0];
#pragma GCC unroll 5
  for (int j = 1; j < kN; ++j) norm = std::max(norm, col[j]);
  return norm;
}

Ldlt5::Mat52 Ldlt5::solve_e12() const {
  const double* a = a_;
  auto L = [a](int i, int j) { return a[j * kN + i]; };
  double x[2][kN];  // the two columns
  for (int j = 0; j < 2; ++j) {
    double* z = x[j];
    for (int i = 0; i < kN; ++i) z[i] = i == j ? 1.0 : 0.0;
    for (int k = 0; k < kN; ++k) std::swap(z[k], z[t_[k]]);  // P b
    // L y = P b: the 4-row panel (right-looking) ...
    for (int k = 0; k < 4; ++k) {
      const double b = z[k];
      for (int i = k + 1; i < 4; ++i) z[i] -= b * L(i, k);
    }
    // ... then row 5 by the gebp kernel (an accumulator from zero, alpha = -1).
    double c = 0.0;
    for (int k = 0; k < 4; ++k) c = c + L(4, k) * z[k];
    z[4] += -1.0 * c;
    // D^+ (Eigen: rows with |d_i| <= DBL_MIN set to zero).
    for (int i = 0; i < kN; ++i) {
      const double d = a[i * 6];
      z[i] = std::abs(d) > std::numeric_limits<double>::min() ? z[i] / d : 0.0;
    }
    // L^T w = y, row-major upper: rows 5..2 by the panel (a dot product from zero) ...
    for (int k = 1; k < 4; ++k) {
      const int i = 4 - k;
      double s = 0.0;
      for (int i3 = 0; i3 < k; ++i3) s += L(i + 1 + i3, i) * z[i + 1 + i3];
      z[i] = (z[i] - s) * 1.0;
    }
    // ... row 1 by the gebp kernel, then the panel's last (empty) step.
    c = 0.0;
    for (int k = 1; k < kN; ++k) c = c + L(k, 0) * z[k];
    z[0] += -1.0 * c;
    z[0] = (z[0] - 0.0) * 1.0;
    for (int k = kN - 1; k >= 0; --k) std::swap(z[k], z[t_[k]]);  // P^T w
  }
  Mat52 Z;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < kN; ++i) Z(i, j) = x[j][i];
  return Z;
}

}  // namespace geo::particles
