#include "particles/engine/neighbour_table.hpp"

#include <algorithm>

namespace geo::particles::operators {

void NeighbourTable::allocate(int n, int new_stride) {
  stride = new_stride;
  count.assign(n, 0);
  idx.assign(static_cast<std::size_t>(n) * stride, 0);
  w.assign(static_cast<std::size_t>(n) * stride, 0.0);
}

void NeighbourTable::compact(int n) {
  int m = 1;
  for (int a = 0; a < n; ++a) m = std::max(m, count[a]);
  if (m >= stride) return;
  // In place, front to back: the destination a * m + k never passes the source a * stride + k.
  for (int a = 0; a < n; ++a) {
    const std::size_t src = static_cast<std::size_t>(a) * stride;
    const std::size_t dst = static_cast<std::size_t>(a) * m;
    for (int k = 0; k < count[a]; ++k) {
      idx[dst + k] = idx[src + k];
      w[dst + k] = w[src + k];
      g0x[dst + k] = g0x[src + k];
      g0y[dst + k] = g0y[src + k];
    }
  }
  stride = m;
  const std::size_t size = static_cast<std::size_t>(n) * m;
  idx.resize(size);
  idx.shrink_to_fit();
  for (auto* v : {&w, &g0x, &g0y}) {
    v->resize(size);
    v->shrink_to_fit();
  }
  gx.assign(size, 0.0);
  gy.assign(size, 0.0);
}

void NeighbourTable::restride(int n, int new_stride) {
  const std::size_t old_size = static_cast<std::size_t>(n) * stride;
  const std::size_t size = static_cast<std::size_t>(n) * new_stride;
  auto move_rows = [&](auto& v) {
    if (v.size() != old_size) return;
    if (new_stride < stride) {
      // Front to back: the destination a * new_stride + k never passes the source.
      for (int a = 0; a < n; ++a)
        std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(a) * stride, count[a],
                    v.begin() + static_cast<std::ptrdiff_t>(a) * new_stride);
      v.resize(size);
      v.shrink_to_fit();
    } else {
      std::remove_reference_t<decltype(v)> grown(size);
      for (int a = 0; a < n; ++a)
        std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(a) * stride, count[a],
                    grown.begin() + static_cast<std::ptrdiff_t>(a) * new_stride);
      v.swap(grown);
    }
  };
  move_rows(idx);
  for (auto* v : {&w, &gx, &gy, &g0x, &g0y}) move_rows(*v);
  stride = new_stride;
}

void NeighbourTable::link_reverse(int n, bool parallel) {
  rev.assign(static_cast<std::size_t>(n) * stride, -1);
#pragma omp parallel for if (parallel) schedule(static)
  for (int a = 0; a < n; ++a) {
    const std::size_t off = row(a);
    for (int k = 0; k < count[a]; ++k) {
      const int b = idx[off + k];
      if (b >= n) continue;
      const std::size_t ob = row(b);
      for (int j = 0; j < count[b]; ++j) {
        if (idx[ob + j] != a) continue;
        rev[off + k] = j;
        break;
      }
    }
  }
}

}  // namespace geo::particles::operators
