// include/quadflow/edge_map.h: the element on each directed edge of a mixed mesh, kept up to
// date while a stage changes elements.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>

#include "quadflow/mixed_mesh.h"

namespace quadflow {

/// The element on each directed edge (of a consistently oriented mesh: each interior edge once
/// each way), kept up to date as elements are added and removed.
class EdgeMap {
public:
  void add(const std::array<int, 4> &e, int id)
  {
    const int n = corner_count(e);
    for(int k = 0; k < n; k++) directed_[edge_key(e[k], e[(k + 1) % n])] = id;
  }
  void remove(const std::array<int, 4> &e)
  {
    const int n = corner_count(e);
    for(int k = 0; k < n; k++) directed_.erase(edge_key(e[k], e[(k + 1) % n]));
  }
  /// the element that has the edge b -> a, i.e. the neighbour across a -> b; -1 if none
  int across(int a, int b) const
  {
    auto it = directed_.find(edge_key(b, a));
    return it == directed_.end() ? -1 : it->second;
  }
  bool has_edge(int a, int b) const
  {
    return directed_.count(edge_key(a, b)) || directed_.count(edge_key(b, a));
  }

private:
  std::unordered_map<std::uint64_t, int> directed_;
};

}  // namespace quadflow
