#pragma once
/// The first-order extrapolation of the body stress to a dummy particle (Feng et al. 2021's
/// first-order boundary; engine/walls.hpp): the weighted least-squares fit
/// sig_b ~ c + G . (x_b - x_w) over the dummy's body neighbours b (weights w_wb = V_b W_wb,
/// basis [1, X/h, Y/h]), exact for a linear stress field (the geostatic state, any K0).
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <optional>

#include "particles/deformation.hpp"
#include "particles/engine/neighbour_table.hpp"
#include "particles/engine/particle_data.hpp"

namespace geo::particles::walls {

/// Largest 2-norm condition number of the scaled 3 x 3 moment matrix A for which the fit is
/// used (its exact value from the symmetric eigenvalues: a rank-deficient A, one body
/// neighbour or all of them on one line, is refused).
inline constexpr double kFitCond = 1e6;
/// Largest sum_b |omega_b| of the value weights (sig_w = sum_b omega_b sig_b) for which the
/// fit is used. On a lattice at h = 1.2 dx the first dummy row has 3 (3.005 at its ends; the
/// old cap of exactly 3 took or refused these by round-off), the diagonal corner dummy 5: that
/// one and distorted neighbourhoods, whose large weights amplify noise, are refused (and
/// extrapolated from the neighbouring dummies' fits, walls.hpp).
inline constexpr double kFitWeights = 3.5;

/// Whether a symmetric moment matrix with extreme eigenvalues lam_min <= lam_max is well posed
/// for a fit: positive definite, 2-norm condition number lam_max / lam_min within kFitCond
/// (false for NaN).
inline bool well_conditioned(double lam_min, double lam_max) {
  return lam_min > 0.0 && lam_max <= kFitCond * lam_min;
}

/// well_conditioned for a symmetric matrix's eigen-decomposition (eigenvalues ascending;
/// false where the solver failed).
template <class Mat>
bool well_conditioned(const Eigen::SelfAdjointEigenSolver<Mat>& es) {
  const auto& lam = es.eigenvalues();
  return es.info() == Eigen::Success && well_conditioned(lam(0), lam(lam.size() - 1));
}

/// A^-1 = V diag(1/lam) V^T of the symmetric N x N A where well_conditioned, else nothing.
template <int N>
std::optional<Eigen::Matrix<double, N, N>> conditioned_inverse(
    const Eigen::Matrix<double, N, N>& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(A);
  if (!well_conditioned(es)) return std::nullopt;
  const Eigen::Matrix<double, N, N>& V = es.eigenvectors();
  return V * es.eigenvalues().cwiseInverse().asDiagonal() * V.transpose();
}

/// The conditioned weighted least-squares fit at dummy w over its body neighbours b (row
/// weights w_wb, basis p_b = basis(b), an N-vector with p_b(0) = 1): A = sum_b w_wb p_b p_b^T;
/// where A is finite and conditioned_inverse exists, calls use(b, omega_b) for each b with
/// omega_b = w_wb A^-1 p_b (omega_b(0) the value weight, the others those of the basis'
/// coefficients) and returns sum_b |omega_b(0)| <= kFitWeights; else returns false without
/// calling `use` (no body neighbour included).
template <int N, class Basis, class Use>
bool conditioned_body_fit(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                          Basis basis, Use use) {
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;
  const std::size_t off = t.row(w);
  const int n_free = d.n_free;
  MatN A = MatN::Zero();
  int n_body = 0;
  for (int k = 0; k < t.count[w]; ++k) {
    const int b = t.idx[off + k];
    if (b < n_free) {
      A += t.w[off + k] * basis(b) * basis(b).transpose();
      ++n_body;
    }
  }
  // No body partner (a dummy out of the body's reach): A = 0, whose smallest eigenvalue is
  // not > 0, so the fit fails; decided here without the eigen solver.
  if (n_body == 0 || !A.allFinite()) return false;
  const std::optional<MatN> Ainv = conditioned_inverse<N>(A);
  if (!Ainv) return false;
  double wabs = 0.0;
  for (int k = 0; k < t.count[w]; ++k) {
    const int b = t.idx[off + k];
    if (b >= n_free) continue;
    const VecN om = t.w[off + k] * (*Ainv * basis(b));
    wabs += std::abs(om(0));
    use(b, om);
  }
  return wabs <= kFitWeights;
}

/// Stress components in the order xx, yy, zz, xy.
using Stress4 = std::array<double, 4>;

struct StressFit {
  bool ok = false;             ///< the fit was well posed (kFitCond, kFitWeights)
  Stress4 value{};             ///< c = the fitted stress at x_w
  Stress4 grad_x{}, grad_y{};  ///< G [stress/length]
  /// The same fit of the body velocity (the ghosts beyond a free surface, walls.hpp).
  Vec2 velocity = Vec2::Zero(), velocity_grad_x = Vec2::Zero(), velocity_grad_y = Vec2::Zero();
  /// The velocity's tangential second-order terms (fit_tangential_quadratic): with
  /// N = (x - x_w) . n, T = (x - x_w) . t, v += velocity_tt T^2 + velocity_nt N T
  /// [velocity/length^2]; zero unless `quadratic`.
  bool quadratic = false;
  Vec2 normal = Vec2::Zero(), tangent = Vec2::Zero();
  Vec2 velocity_tt = Vec2::Zero(), velocity_nt = Vec2::Zero();
  /// The fitted (linear) stress at (x, y); (xw, yw) = the dummy's position.
  Stress4 at(double x, double y, double xw, double yw) const;
  /// The fitted velocity at (x, y) (with the quadratic terms where they were fitted).
  Vec2 velocity_at(double x, double y, double xw, double yw) const;
  /// The fitted velocity's derivative along the unit vector s at (x, y), dv/ds [1/time]
  /// (exact for the fit: its linear part, plus the quadratic terms' where they were fitted).
  Vec2 velocity_derivative_at(const Vec2& s, double x, double y, double xw, double yw) const;
};

/// The fit at dummy w from its table row, at the current positions.
StressFit fit_body_stress(const engine::ParticleData& d, const operators::NeighbourTable& t, int w,
                          double h);

/// Refits f's velocity (a well-posed first-order fit, f.ok) of a dummy facing a wall with unit
/// normal n (into the body) in the basis [1, N, T, T^2, N T] / h powers (t = (-n_y, n_x)),
/// exact for a velocity quadratic along the wall (the gravity column's compaction) and for any
/// linear one. A full quadratic is rank-deficient in the first dummy row (its body neighbours
/// lie in two rows), hence T^2 and N T only. Used where the 5 x 5 moment matrix is
/// conditioned within kFitCond and the value weights at x_w within kFitWeights, else f is left
/// first order (f.quadratic false).
void fit_tangential_quadratic(const engine::ParticleData& d, const operators::NeighbourTable& t,
                              int w, double h, const Vec2& n, StressFit& f);

}  // namespace geo::particles::walls
