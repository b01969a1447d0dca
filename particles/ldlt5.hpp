#pragma once
/// A fixed-size LDL^T factorisation with symmetric pivoting of the scaled 5 x 5 SSPH moment
/// matrix K (ssph_operator.hpp), P K P^T = L D L^T, and the solve K Z = [e1 e2] for the two
/// gradient rows. It repeats Eigen 3.4's LDLT<Matrix5d> (ldlt_inplace<Lower>::unblocked and
/// LDLT::solve of a 5 x 2 right-hand side through triangular_solve_matrix: the 4-row panel,
/// then the gebp update of the fifth row) operation by operation, so its factors and Z are
/// bit-identical to Eigen's (tests/particles/test_ldlt5.cpp checks this on random, graded and
/// ill-conditioned matrices), without Eigen's dynamic-size blocking machinery (issue 22: the
/// 5 x 2 solve through the blocked kernels was 13 % of an SSPH step).
#include <Eigen/Dense>

namespace geo::particles {

class Ldlt5 {
 public:
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  using Mat52 = Eigen::Matrix<double, 5, 2>;

  /// Factorises K (its lower triangle is read). Returns false, leaving the object unusable,
  /// where Eigen's factorisation would meet a zero pivot (|d_k| = 0, including the all-zero
  /// diagonal) or a non-finite value: the caller then takes Eigen's path, which handles those
  /// cases (and reports info() != Success) as before.
  bool factor(const Mat5& K);

  /// |D| of the factorisation (Eigen's vectorD().cwiseAbs()).
  double abs_d(int i) const { return a_[i * 6] < 0.0 ? -a_[i * 6] : a_[i * 6]; }
  /// max |L_ij|, i > j (the unit lower factor's largest off-diagonal entry).
  double max_abs_l() const;

  /// Z = K^-1 [e1 e2] (Eigen's LDLT::solve(Mat52::Identity())).
  Mat52 solve_e12() const;

  /// ||K^-1||_1 = ||L^-T D^-1 L^-1||_1 from the factors (the symmetric permutation keeps the
  /// 1-norm), computed explicitly: not an estimate, and not bit-identical to anything of
  /// Eigen's (ssph_operator.cpp uses it, with slack, in an upper bound of the condition number).
  double inverse_norm1() const;

 private:
  double a_[25];  ///< the factors in Eigen's col-major layout: a_[j * 5 + i] = L_ij (i > j), D_j
  int t_[5];      ///< the transpositions: step k swapped rows/columns k and t_[k]
};

}  // namespace geo::particles
