#include "particles/deformation.hpp"

#include <cmath>
#include <numbers>

namespace geo::particles {

void MpsDeformation::add_row(int a, int n, const int* idx, const double* w, const double* X,
                             const double* Y, const double* x, const double* y) {
#if defined(__SSE2__)
  MpsLanes v;
  v.ad = _mm_setr_pd(a_(0, 0), a_(1, 1)), v.ao = _mm_setr_pd(a_(0, 1), 0.0);
  v.b0 = _mm_setr_pd(b_(0, 0), b_(1, 0)), v.b1 = _mm_setr_pd(b_(0, 1), b_(1, 1));
  const __m128d Ra = _mm_setr_pd(X[a], Y[a]), ra = _mm_setr_pd(x[a], y[a]);
  for (int k = 0; k < n; ++k) {
    const int b = idx[k];
    v.add(w[k], _mm_sub_pd(_mm_setr_pd(X[b], Y[b]), Ra), _mm_sub_pd(_mm_setr_pd(x[b], y[b]), ra));
  }
  set_sums(v);
#else
  for (int k = 0; k < n; ++k) {
    const int b = idx[k];
    add(w[k], X[b] - X[a], Y[b] - Y[a], x[b] - x[a], y[b] - y[a]);
  }
#endif
}

bool MpsDeformation::compute(FFormula formula, Mat2& F) const {
  const double a00 = a_(0, 0), a01 = a_(0, 1), a11 = a_(1, 1);
  const double det = a00 * a11 - a01 * a01;
  const double scale = a00 * a11;
  if (!(std::abs(det) > 1e-12 * std::abs(scale)) || !std::isfinite(det)) return false;
  Mat2 ainv;
  ainv << a11, -a01, -a01, a00;
  ainv /= det;
  if (formula == FFormula::corrected)
    F = b_ * ainv;
  else
    F = ainv * b_.transpose();
  return F.allFinite();
}

void polar_decomposition_2d(const Mat2& F, Mat2& R, Mat2& U) {
  R = rotation(polar_angle(F));
  U = R.transpose() * F;
}

double gn_spin_12(const Mat2& F_n, const Mat2& F_np1, double dt) {
  return gn_spin_12_from_angles(polar_angle(F_n), polar_angle(F_np1), dt);
}

double gn_spin_12_from_angles(double theta_n, double theta_np1, double dt) {
  double d = theta_np1 - theta_n;
  if (d > std::numbers::pi) d -= 2.0 * std::numbers::pi;
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return -d / dt;
}

}  // namespace geo::particles
