#pragma once
/// The neighbour table of the operator particles 0..n_op-1: a fixed stride per particle, the
/// neighbour indices, the kernel weights w_ab = V_b W_ab (Eq. (11), Shepard averages,
/// hourglass control) and the gradient weights G_ab (grad f_a ~ sum_b (f_b - f_a) G_ab) at
/// the current configuration (gx, gy) and, in the reference configuration, G0_ab (g0x, g0y);
/// for the adjoint divergence the reverse index rev: b = idx[row(a) + k] has a at
/// idx[row(b) + rev[row(a) + k]] (-1: b has no row, b >= the rows linked).
#include <cstddef>
#include <vector>

namespace geo::particles::operators {

struct NeighbourTable {
  int stride = 0;
  std::vector<int> count, idx;
  std::vector<int> rev;  ///< reverse index (link_reverse; empty unless built)
  std::vector<double> w, gx, gy, g0x, g0y;

  /// Offset of particle a's row.
  std::size_t row(int a) const { return static_cast<std::size_t>(a) * stride; }
  /// Sizes count, idx and w for n particles of the given stride (gradients: by the builder).
  void allocate(int n, int new_stride);
  /// Reference configuration: shrinks the stride to the largest count (rows kept; gx, gy
  /// zeroed at the new size).
  void compact(int n);
  /// Sets the stride to new_stride >= every count of rows 0..n-1, moving the rows (idx, w
  /// and those of gx, gy, g0x, g0y sized for the old stride; the others are left empty) and
  /// releasing the memory of a larger stride.
  void restride(int n, int new_stride);
  /// Fills rev for the rows of particles 0..n-1 (a gather: each row searches its neighbours'
  /// rows; independent of the thread count). Supports are symmetric (the same cut-off
  /// distance both ways), so every b < n in a's row has a in its own.
  void link_reverse(int n, bool parallel);
};

}  // namespace geo::particles::operators
