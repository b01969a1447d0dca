// NeighbourTable::restride (particles/engine/neighbour_table.hpp): the rows survive a smaller
// and a larger stride entry for entry, arrays of another size stay untouched.
#include <catch2/catch.hpp>
#include <vector>

#include "particles/engine/neighbour_table.hpp"

using geo::particles::operators::NeighbourTable;

namespace {

/// Entry k of row a: a value no other entry has.
double value(int a, int k, int array) { return 100.0 * array + 10.0 * a + k + 0.5; }

void fill(NeighbourTable& t, int n) {
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < t.count[a]; ++k) {
      const std::size_t i = t.row(a) + k;
      t.idx[i] = 10 * a + k;
      t.w[i] = value(a, k, 1);
      t.gx[i] = value(a, k, 2);
      t.gy[i] = value(a, k, 3);
    }
}

void check_rows(const NeighbourTable& t, int n) {
  const std::size_t size = static_cast<std::size_t>(n) * t.stride;
  REQUIRE(t.idx.size() == size);
  for (const auto* v : {&t.w, &t.gx, &t.gy}) REQUIRE(v->size() == size);
  CHECK(t.g0x.empty());
  CHECK(t.g0y.empty());
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < t.count[a]; ++k) {
      const std::size_t i = t.row(a) + k;
      CHECK(t.idx[i] == 10 * a + k);
      CHECK(t.w[i] == value(a, k, 1));
      CHECK(t.gx[i] == value(a, k, 2));
      CHECK(t.gy[i] == value(a, k, 3));
    }
}

}  // namespace

TEST_CASE("neighbour table: restride keeps every row (smaller and larger stride)",
          "[particles][neighbour_table]") {
  const int n = 4;
  NeighbourTable t;
  t.allocate(n, 9);
  t.gx.assign(static_cast<std::size_t>(n) * 9, 0.0);
  t.gy.assign(t.gx.size(), 0.0);
  t.count = {2, 6, 0, 6};
  fill(t, n);
  t.restride(n, 6);  // the largest count: rows packed end to end
  CHECK(t.stride == 6);
  check_rows(t, n);
  t.restride(n, 11);
  CHECK(t.stride == 11);
  check_rows(t, n);
}
