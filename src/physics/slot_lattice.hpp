// SlotLattice: the spots robots stand on (docs/physics.md "Slots"). Each cell is split into
// per_cell x per_cell square slots, and the slots of all cells form one lattice over the
// arena: the execution layer plans on it. Plain geometry, no engine.
#pragma once

#include <cmath>
#include <vector>

#include "core/cell.hpp"

namespace swarmnav::physics {

struct SlotLattice {
  int cells = 10;          // the grid's side, in cells
  int per_cell = 1;        // slots along a cell's side
  double cell_size = 0.5;  // metres

  int side() const { return cells * per_cell; }  // slots along the arena's side
  int count() const { return side() * side(); }
  double slot_size() const { return cell_size / per_cell; }
  int x(int slot) const { return slot % side(); }
  int y(int slot) const { return slot / side(); }
  double centre_x(int slot) const { return (x(slot) + 0.5) * slot_size(); }
  double centre_y(int slot) const { return (y(slot) + 0.5) * slot_size(); }
  // the grid index of the cell a slot lies in
  int cell_of(int slot) const { return (y(slot) / per_cell) * cells + x(slot) / per_cell; }
  // slot `local` of a cell, row-major from its bottom-left slot
  int slot_in(int cell, int local) const {
    const int cx = cell % cells, cy = cell / cells;
    return (cy * per_cell + local / per_cell) * side() + cx * per_cell + local % per_cell;
  }
  // the slot next to `slot` in a direction, or -1 past the arena's edge
  int neighbour(int slot, Action d) const {
    const Cell c = moved({x(slot), y(slot)}, d);
    if (c.x < 0 || c.y < 0 || c.x >= side() || c.y >= side()) return -1;
    return c.y * side() + c.x;
  }
  std::vector<int> slots_of(int cell) const {
    std::vector<int> out;
    for (int k = 0; k < per_cell * per_cell; ++k) out.push_back(slot_in(cell, k));
    return out;
  }
};

// slots along a cell's side for `robots` robots that may all stand in one cell: the smallest
// square lattice with a slot each (a lone robot stands on the cell's centre)
inline int slots_per_cell(int robots) {
  int k = 1;
  while (k * k < robots) ++k;
  return k;
}

// the most robots of footprint radius `radius` (m) one cell holds: a slot must hold the disc a
// robot sweeps when it turns in place
inline int cell_capacity(double cell_size, double radius) {
  const int k = static_cast<int>(std::floor(cell_size / (2.0 * radius)));
  return k * k;
}

}  // namespace swarmnav::physics
