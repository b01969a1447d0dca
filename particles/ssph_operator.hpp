#pragma once
/// SSPH gradient weights of one particle, the paper's Eqs. (1)-(6) (Batra & Zhang 2008,
/// difference form, docs/particles.md §2.2):
///   K = sum_b W~_b P_b P_b^T,  P_b = [X, Y, X^2, Y^2, XY] (X = x_b - x_a, Y = y_b - y_a),
///   W~_b = (m_b/rho_b) W_ab,  Q = K^-1 sum_b W~_b P_b (f_b - f_a),
///   Q = [f_x, f_y, f_xx/2, f_yy/2, f_xy] (Eq. (2)).
/// The basis is scaled by h (P = [X/h, Y/h, X^2/h^2, ...], docs/particles.md §2.6) and K is
/// factorised, never inverted. Only the two gradient rows are needed:
///   G_ab = [K^-1 P_b]_{1:2} W~_b,   grad f(x_a) = sum_b (f_b - f_a) G_ab,
/// exact for quadratic f whenever K is regular. The paper's Eqs. (9), (10) use
/// m_b W_ab = rho_b W~_b instead of W~_b on the right-hand side; the caller applies rho_b.
#include <Eigen/Dense>

#include "particles/numerics.hpp"

namespace geo::particles {

using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec5 = Eigen::Matrix<double, 5, 1>;

/// How the 5 x 5 system was solved at a particle.
enum SolveMode : signed char {
  kSolveFailed = 0,       ///< K (and any fallback) numerically singular
  kSolveFirstOrder = 1,   ///< first-order (2 x 2) least-squares fallback
  kSolveSecondOrder = 2,  ///< the 5 x 5 system, as in the paper
  kSolveRegularised = 3,  ///< the 5 x 5 system with Tikhonov / truncated-SVD regularisation
  kSolveSph = 4,          ///< SPH weights V_b grad W_ab (ill_conditioned "sph", engine/weights.cpp)
  kSolveGraded = 5,       ///< graded: a blend of the orders (graded_gradient_weights)
  kSolveIsolated = 6,     ///< no neighbour in the support: no gradient (engine/weights.cpp)
  kSolveZerothOrder = 7,  ///< first_order failed too: the zero-sum SPH gradient (weights.cpp)
};

struct SolveSettings {
  KSolver solver = KSolver::ldlt;
  IllConditioned ill = IllConditioned::none;
  double fallback_cond = 1e6;
  double cond_limit = 1e12;
  double regularization = 1e-6;
  /// ldlt only: where the fixed-size factors decide cond <= threshold without the 1-norm
  /// estimate (the expensive part: about ten 5 x 5 solves) — a rigorous upper bound within
  /// the threshold, or a pivot ratio (a lower bound) above it — skip the estimate and return
  /// SolveResult::cond_deferred; ssph_condition_ldlt() gives the exact value later.
  bool defer_cond = false;
};

struct SolveResult {
  double cond = 0.0;  ///< condition number of the scaled 5 x 5 K (see KSolver); NaN if deferred
  SolveMode mode = kSolveFailed;
  bool cond_deferred = false;  ///< SolveSettings::defer_cond took effect
};

/// Scaled moment matrix K (basis divided by h) of n neighbours at relative positions
/// (rx, ry) with weights wt (= W~_b).
Mat5 ssph_moment_matrix(int n, const double* rx, const double* ry, const double* wt, double h);

/// The lower triangle of ssph_moment_matrix with the same arithmetic per entry, mirrored into
/// the upper one (LDLT and the symmetric eigen solver read only the lower triangle).
Mat5 ssph_moment_matrix_lower(int n, const double* rx, const double* ry, const double* wt,
                              double h);

/// The condition number ssph_gradient_weights reports with KSolver::ldlt (bit-identical).
double ssph_condition_ldlt(int n, const double* rx, const double* ry, const double* wt, double h);

/// 2-norm condition number |lambda|_max / |lambda|_min of a symmetric matrix (inf if singular).
double condition_number_2(const Mat5& K);

/// Gradient weights G_ab (gx, gy) [1/length] of n neighbours. cond is, for KSolver ldlt and
/// lu, max(1-norm estimate ||K||_1 ||K^-1||_1 of the factorisation, pivot ratio
/// max|d_i|/min|d_i|) (infinite for a zero pivot), for KSolver eigen the exact 2-norm value.
/// On kSolveFailed gx, gy are zero.
SolveResult ssph_gradient_weights(int n, const double* rx, const double* ry, const double* wt,
                                  double h, const SolveSettings& s, double* gx, double* gy);

/// First-order least-squares gradient weights G_ab = [K1^-1 P1_b] wt_b, P1 = [X, Y]
/// (exact for linear fields). Returns the 2-norm condition number of the scaled K1 (inf if
/// singular, then gx, gy are zero).
double first_order_gradient_weights(int n, const double* rx, const double* ry, const double* wt,
                                    double h, double* gx, double* gy);

/// The graded operator (ill_conditioned "graded"): gradient weights that reproduce constants
/// (sum_b G_ab = 0, so grad f_a = sum_b f_b G_ab = sum_b (f_b - f_a) G_ab: the sum and the
/// difference form see the same operator) at the highest order the neighbourhood supports,
///   G = b2 G2 + (1 - b2) (b1 G1 + (1 - b1) G0),
/// G2 the least-squares gradient of the basis [1, X, Y, X^2, Y^2, XY] (6 x 6, exact for
/// quadratic f), G1 of [1, X, Y] (3 x 3, exact for linear f), G0 the SPH gradient g_b
/// (sph_gx, sph_gy: V_b grad_a W_ab) made zero-sum, g_b - wt_b sum_c g_c / sum_c wt_c (exact
/// for constants). The blend factors fall continuously with the 2-norm condition numbers c2,
/// c1 of the scaled 6 x 6 and 3 x 3 moment matrices: b = 1 for c <= c_full, 0 for c >= 10
/// c_full, a smoothstep in log c between; c_full = fallback_cond for b2, kGradedFirstOrderCond
/// for b1. Linear fields are exact wherever b1 > 0 or b2 > 0. Returns cond = c2, mode
/// kSolveSecondOrder (b2 = 1), kSolveFirstOrder (b2 = 0, b1 = 1), kSolveGraded (else),
/// kSolveFailed (b2 = b1 = 0 and no kernel gradient: gx = gy = 0). sph_gx/gx and sph_gy/gy
/// may alias.
SolveResult graded_gradient_weights(int n, const double* rx, const double* ry, const double* wt,
                                    double h, const SolveSettings& s, const double* sph_gx,
                                    const double* sph_gy, double* gx, double* gy);

/// The 3 x 3 level of graded_gradient_weights is fully used up to this condition number.
inline constexpr double kGradedFirstOrderCond = 1e4;

/// Blend factor of graded_gradient_weights: 1 for c <= c_full, 0 for c >= 10 c_full (and for
/// NaN), 3t^2 - 2t^3 with t = log10(10 c_full / c) between.
double graded_blend(double c, double c_full);

}  // namespace geo::particles
