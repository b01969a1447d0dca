#pragma once
/// Boundary classes of the body particles for the residual check (particles/README.md,
/// "Boundary residuals"), at the current positions. One class per particle, the first that
/// applies:
///  - corner: the lattice site next to the particle is empty in two orthogonal directions
///    (no particle of any kind within dx/2 of x_a + dx e for e = +-e_x and e = +-e_y);
///  - wall_adjacent: a wall, dummy or prescribed particle is in the particle's support (the
///    free-surface ghosts of free_surface "ghost" excluded: they stand for the missing body);
///  - free_surface: the Marrone flag (free_surface.hpp, lambda < 0.75);
///  - interior: the rest (its support may still be truncated: the row below a surface).
#include <string>
#include <vector>

namespace geo::particles {
class Simulation;
}

namespace geo::particles::residual {

enum class ParticleClass { interior = 0, free_surface = 1, wall_adjacent = 2, corner = 3 };
inline constexpr int kClassCount = 4;
std::string to_string(ParticleClass c);

struct Classification {
  std::vector<ParticleClass> cls;       ///< per body particle
  std::vector<double> lambda;           ///< Marrone's lambda_min
  std::vector<int> free_surface;        ///< Marrone flag
  std::vector<int> open;                ///< empty neighbour sites: bits +x 1, -x 2, +y 4, -y 8
  std::vector<int> boundary_neighbors;  ///< wall / dummy / prescribed particles in the support
};

/// Classifies the body particles 0..n_free-1 of `sim` (its neighbour table is current).
Classification classify(const Simulation& sim);

}  // namespace geo::particles::residual
