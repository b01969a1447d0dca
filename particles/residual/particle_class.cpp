#include "particles/residual/particle_class.hpp"

#include <cmath>

#include "particles/engine/free_surface_ghosts.hpp"
#include "particles/free_surface.hpp"
#include "particles/simulation.hpp"

namespace geo::particles::residual {

std::string to_string(ParticleClass c) {
  switch (c) {
    case ParticleClass::interior:
      return "interior";
    case ParticleClass::free_surface:
      return "free_surface";
    case ParticleClass::wall_adjacent:
      return "wall_adjacent";
    case ParticleClass::corner:
      return "corner";
  }
  return "?";
}

Classification classify(const Simulation& sim) {
  const int n = sim.n_free();
  Classification c;
  c.lambda = renormalisation_lambda_min(sim);
  c.free_surface = free_surface_flags(c.lambda);
  c.cls.assign(n, ParticleClass::interior);
  c.open.assign(n, 0);
  c.boundary_neighbors.assign(n, 0);
  const double dx = sim.dx();
  const std::vector<double>&x = sim.x(), &y = sim.y();
  for (int a = 0; a < n; ++a) {
    int filled = 0;  // bits as `open`
    for (int k = 0; k < sim.neighbor_count(a); ++k) {
      const int b = sim.neighbor(a, k);
      if (walls::is_ghost(sim.problem().groups, sim.particle_data(), b)) continue;  // not a wall
      if (!sim.is_free(b)) ++c.boundary_neighbors[a];
      const double rx = x[b] - x[a], ry = y[b] - y[a];
      for (int d = 0; d < 4; ++d) {
        const double ex = d == 0   ? 1.0
                          : d == 1 ? -1.0
                                   : 0.0,
                     ey = d == 2   ? 1.0
                          : d == 3 ? -1.0
                                   : 0.0;
        if (std::hypot(rx - dx * ex, ry - dx * ey) < 0.5 * dx) filled |= 1 << d;
      }
    }
    c.open[a] = ~filled & 15;
    const bool open_x = (c.open[a] & 3) != 0, open_y = (c.open[a] & 12) != 0;
    if (open_x && open_y)
      c.cls[a] = ParticleClass::corner;
    else if (c.boundary_neighbors[a] > 0)
      c.cls[a] = ParticleClass::wall_adjacent;
    else if (c.free_surface[a])
      c.cls[a] = ParticleClass::free_surface;
  }
  return c;
}

}  // namespace geo::particles::residual
