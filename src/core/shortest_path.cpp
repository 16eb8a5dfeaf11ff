#include "core/shortest_path.hpp"

#include <limits>

namespace swarmnav {

namespace {

// one BFS sweep that also counts shortest paths (counts saturate instead of wrapping)
struct Sweep {
  std::vector<int> dist;
  std::vector<std::uint64_t> count;
  std::vector<int> order;  // cell indices in visiting order
};

Sweep sweep(const Grid& grid, const BlockMask& blocked, Cell from) {
  Sweep s;
  s.dist.assign(grid.cell_count(), kUnreachable);
  s.count.assign(grid.cell_count(), 0);
  if (!grid.contains(from) || blocked[grid.index(from)]) return s;
  s.order.reserve(grid.cell_count());
  const int origin = grid.index(from);
  s.dist[origin] = 0;
  s.count[origin] = 1;
  s.order.push_back(origin);
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  for (std::size_t head = 0; head < s.order.size(); ++head) {
    const int i = s.order[head];
    for (Action a : kActions) {
      const Cell next = moved(grid.cell(i), a);
      if (!grid.contains(next)) continue;
      const int j = grid.index(next);
      if (blocked[j]) continue;
      if (s.dist[j] == kUnreachable) {
        s.dist[j] = s.dist[i] + 1;
        s.order.push_back(j);
      }
      // every predecessor on a shortest path adds its count
      if (s.dist[j] == s.dist[i] + 1) s.count[j] = s.count[j] > kMax - s.count[i] ? kMax : s.count[j] + s.count[i];
    }
  }
  return s;
}

}  // namespace

std::vector<int> bfs_distances(const Grid& grid, const BlockMask& blocked, Cell from) {
  return sweep(grid, blocked, from).dist;
}

std::vector<Cell> bfs_order(const Grid& grid, const BlockMask& blocked, Cell from) {
  const Sweep s = sweep(grid, blocked, from);
  std::vector<Cell> cells;
  cells.reserve(s.order.size());
  for (int i : s.order) cells.push_back(grid.cell(i));
  return cells;
}

ShortestPaths shortest_paths(const Grid& grid, const BlockMask& blocked, Cell from, Cell to) {
  if (!grid.contains(to)) return {};
  return shortest_path_tree(grid, blocked, from).to(grid.index(to));
}

ShortestPathTree shortest_path_tree(const Grid& grid, const BlockMask& blocked, Cell from) {
  Sweep s = sweep(grid, blocked, from);
  return {std::move(s.dist), std::move(s.count)};
}

}  // namespace swarmnav
