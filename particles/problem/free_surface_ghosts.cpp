#include "particles/problem/free_surface_ghosts.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "common/error.hpp"

namespace geo::particles::problem {

namespace {

/// Lattice site of a position (spacing dx, origin o) as one key.
std::int64_t site_key(long i, long j) {
  return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j);
}

}  // namespace

Problem with_free_surface_ghosts(Problem pb, double support, const std::string& file) {
  for (const Group& g : pb.groups)
    if (std::isfinite(g.release_time))
      throw InputError(file, "/options/free_surface",
                       "\"ghost\" cannot be combined with a group that has a release_time (" +
                           g.label +
                           "): the ghosts are built once on the initial free surface, which a "
                           "released group changes");
  Particles& P = pb.particles;
  const int n_body = pb.n_body();
  if (n_body == 0) return pb;
  const double dx = pb.dx, ox = P.X[0], oy = P.Y[0];
  auto index = [&](double v, double o) { return std::lround((v - o) / dx); };
  // Every particle blocks its nearest lattice site of the (first) body's lattice.
  std::unordered_set<std::int64_t> occupied;
  for (std::size_t p = 0; p < P.size(); ++p)
    occupied.insert(site_key(index(P.X[p], ox), index(P.Y[p], oy)));
  // Layers: sites at k dx < support from the outer particle (two at h = 1.2 dx).
  const int layers = static_cast<int>(std::floor(support / dx * (1.0 - 1e-10)));
  const int ei[4] = {1, -1, 0, 0}, ej[4] = {0, 0, 1, -1};
  // Ghost sites must lie within the support of a body particle.
  std::unordered_set<std::int64_t> body_sites;
  for (int p = 0; p < n_body; ++p)
    body_sites.insert(site_key(index(P.X[p], ox), index(P.Y[p], oy)));
  const int reach = static_cast<int>(std::ceil(support / dx));
  auto near_body = [&](long i, long j) {
    for (int di = -reach; di <= reach; ++di)
      for (int dj = -reach; dj <= reach; ++dj)
        if (dx * std::hypot(di, dj) < support && body_sites.count(site_key(i + di, j + dj)))
          return true;
    return false;
  };
  Particles G;
  std::unordered_set<std::int64_t> made;
  // Walks outwards from the body particles, then from the dummy particles of walls and
  // prescribed groups (the body's surface continued past a wall's edge, e.g. beside a clamp).
  for (std::size_t s = 0; s < P.size(); ++s) {
    const bool body = static_cast<int>(s) < n_body;
    if (!body && pb.groups[P.group[s]].stress != GroupStress::dummy) continue;
    const long i0 = index(P.X[s], ox), j0 = index(P.Y[s], oy);
    const int src_body = body ? P.body[s] : 0;
    for (int e = 0; e < 4; ++e) {
      for (int k = 1; k <= layers; ++k) {
        const long i = i0 + k * ei[e], j = j0 + k * ej[e];
        const std::int64_t key = site_key(i, j);
        if (occupied.count(key)) break;  // not open, or a gap narrower than the layers
        if (made.count(key) || (!body && !near_body(i, j))) continue;
        made.insert(key);
        G.X.push_back(ox + static_cast<double>(i) * dx);
        G.Y.push_back(oy + static_cast<double>(j) * dx);
        G.kind.push_back(Kind::wall);
        G.body.push_back(-1);
        G.li.push_back(P.li[s] + k * ei[e]);
        G.lj.push_back(P.lj[s] + k * ej[e]);
        const double rho = pb.bodies[src_body].density;
        G.mass.push_back(rho * dx * dx);
        G.rho0.push_back(rho);
        G.initial.push_back(pb.bodies[src_body].material.initial);
        G.initial.back().stress.setZero();
      }
    }
  }
  if (G.X.empty()) return pb;
  Group g;
  g.name = kGhostGroup;
  g.label = "free-surface ghosts";
  g.kind = Kind::wall;
  g.contact = Contact::traction_free;
  g.stress = GroupStress::dummy;
  g.density = pb.bodies[0].density;
  g.json_path = "/options/free_surface";
  const int gi = static_cast<int>(pb.groups.size());
  pb.groups.push_back(g);
  G.group.assign(G.X.size(), gi);
  // Insert after the body particles (the dummy range starts there; releases take the last).
  auto insert = [&](auto& to, const auto& from) {
    to.insert(to.begin() + n_body, from.begin(), from.end());
  };
  insert(P.X, G.X);
  insert(P.Y, G.Y);
  insert(P.kind, G.kind);
  insert(P.body, G.body);
  insert(P.group, G.group);
  insert(P.li, G.li);
  insert(P.lj, G.lj);
  insert(P.mass, G.mass);
  insert(P.rho0, G.rho0);
  insert(P.initial, G.initial);
  if (!P.vx0.empty()) {
    const std::vector<double> zero(G.X.size(), 0.0);
    insert(P.vx0, zero);
    insert(P.vy0, zero);
  }
  return pb;
}

}  // namespace geo::particles::problem
