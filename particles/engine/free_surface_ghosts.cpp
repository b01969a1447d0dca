#include "particles/engine/free_surface_ghosts.hpp"

#include <cmath>
#include <limits>

namespace geo::particles::walls {

bool is_ghost(const std::vector<problem::Group>& groups, const engine::ParticleData& d, int p) {
  const int g = d.group[p];
  return g >= 0 && groups[g].contact == problem::Contact::traction_free;
}

std::vector<GhostPlane> ghost_planes(const std::vector<problem::Group>& groups,
                                     const engine::ParticleData& d,
                                     const operators::NeighbourTable& t) {
  // N: the lattice axis along which the nearest body particle of the row lies (the walk
  // that made the ghost); if none does (a ghost beyond a wall's edge, continuing the body's
  // surface past a clamp), the nearest other dummy along an axis. depth: that distance less
  // dx/2. source: the nearest body particle along N, else the nearest body neighbour.
  std::vector<GhostPlane> planes(d.n_dummy_end - d.n_free);
  for (int w = d.n_free; w < d.n_dummy_end; ++w) {
    if (!is_ghost(groups, d, w)) continue;
    const double dx = std::sqrt(d.m[w] / d.rho0[w]);
    const std::size_t off = t.row(w);
    double best_body = std::numeric_limits<double>::infinity(), best_wall = best_body;
    double nearest = best_body;
    Vec2 n_body = Vec2::Zero(), n_wall = Vec2::Zero();
    int s_body = -1, s_any = -1;
    for (int k = 0; k < t.count[w]; ++k) {
      const int b = t.idx[off + k];
      const Vec2 r(d.X[b] - d.X[w], d.Y[b] - d.Y[w]);
      const double len = r.norm();
      if (b < d.n_free && len < nearest) {
        nearest = len;
        s_any = b;
      }
      if (is_ghost(groups, d, b)) continue;
      const int i = std::abs(r(0)) >= std::abs(r(1)) ? 0 : 1;
      if (std::abs(r(1 - i)) > 0.25 * dx) continue;  // not on an axis through x_w
      Vec2 n = Vec2::Zero();
      n(i) = r(i) > 0.0 ? 1.0 : -1.0;
      const double along = std::abs(r(i));
      if (b < d.n_free && along < best_body) {
        best_body = along;
        n_body = n;
        s_body = b;
      } else if (b >= d.n_free && along < best_wall) {
        best_wall = along;
        n_wall = n;
      }
    }
    if (s_any < 0) continue;  // no body neighbour: an inert ghost (Shepard values)
    GhostPlane& g = planes[w - d.n_free];
    const bool body = s_body >= 0;
    if (!body && !std::isfinite(best_wall)) continue;
    g.normal = body ? n_body : n_wall;
    g.depth = (body ? best_body : best_wall) - 0.5 * dx;
    g.source = body ? s_body : s_any;
  }
  return planes;
}

Vec2 current_normal(const GhostPlane& g, const engine::ParticleData& d) {
  const double th = d.theta[g.source], c = std::cos(th), s = std::sin(th);
  return Vec2(c * g.normal(0) - s * g.normal(1), s * g.normal(0) + c * g.normal(1));
}

Mat2 traction_free_stress(const Mat2& S, const Mat2& Sp, const Vec2& n) {
  const Vec2 tp = Sp * n;  // the traction on the plane
  const double tn = n.dot(tp);
  return S - 2.0 * (tp * n.transpose() + n * tp.transpose() - tn * n * n.transpose());
}

}  // namespace geo::particles::walls
