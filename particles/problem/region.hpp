#pragma once
/// Regions of a run file and their cell-centred lattice filling (docs/problems.md, "Format
/// handles"): a rectangle [x0, y0, x1, y1] with (x1 - x0)/dx = n holds the particles
/// x0 + dx/2 + i dx; a polygon is filled on the lattice of its bounding box's lower-left
/// corner with the cell centres that lie inside it.
#include <string>
#include <vector>

#include "common/json_input.hpp"
#include "particles/deformation.hpp"

namespace geo::particles::problem {

struct Region {
  enum class Shape { rectangle, polygon } shape = Shape::rectangle;
  std::vector<Vec2> points;  ///< rectangle: lower-left, upper-right; polygon: vertices
  /// Exact area (shoelace formula for polygons).
  double area() const;
  /// Point in region (boundary excluded up to a tolerance tol).
  bool contains(const Vec2& p, double tol) const;
  /// Smallest side (rectangle) or 0 for a polygon (no thickness check).
  double thickness() const;
};

/// A cell-centred lattice point with its indices in the region's lattice.
struct LatticePoint {
  Vec2 x;
  int i = 0, j = 0;
};

/// Reads {"rectangle": [x0, y0, x1, y1]} or {"polygon": [[x, y], ...]} under `key`.
/// Errors (InputError with the JSON path): not exactly one shape, x1 <= x0, rectangle sides
/// not multiples of dx, fewer than 3 polygon points, a self-intersecting or zero-area polygon.
Region read_region(ObjectReader& parent, const std::string& key, double dx);

/// The cell centres of the region's lattice (row by row, bottom to top).
std::vector<LatticePoint> fill_region(const Region& r, double dx);

}  // namespace geo::particles::problem
