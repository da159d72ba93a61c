// Meshes built in code for the core's tests: grids in the plane and on analytic surfaces.
#pragma once
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "quadflow/mixed_mesh.h"

namespace fixtures {

/// An nx by ny grid of unit quads, counter-clockwise, boundary nodes locked.
inline quadflow::MixedMesh quad_grid(int nx, int ny)
{
  quadflow::MixedMesh m;
  for(int j = 0; j <= ny; j++)
    for(int i = 0; i <= nx; i++) {
      m.points.emplace_back(i, j, 0.);
      m.params.emplace_back(i, j);
      m.locked.push_back(i == 0 || j == 0 || i == nx || j == ny);
    }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for(int j = 0; j < ny; j++)
    for(int i = 0; i < nx; i++)
      m.elements.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

/// Splits element k of a quad mesh into two triangles along its diagonal 0-2.
inline void split_quad(quadflow::MixedMesh &m, std::size_t k)
{
  const auto q = m.elements[k];
  m.elements[k] = {q[0], q[1], q[2], -1};
  m.elements.push_back({q[0], q[2], q[3], -1});
}

/// Directed boundary edges (used once) of a mesh.
inline std::set<std::pair<int, int>> boundary_edges(const quadflow::MixedMesh &m)
{
  std::set<std::pair<int, int>> directed;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++) directed.insert({e[k], e[(k + 1) % n]});
  }
  std::set<std::pair<int, int>> boundary;
  for(const auto &d : directed)
    if(!directed.count({d.second, d.first})) boundary.insert(d);
  return boundary;
}

/// True when every directed edge is used once (manifold, consistently oriented).
inline bool consistently_oriented(const quadflow::MixedMesh &m)
{
  std::set<std::pair<int, int>> directed;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++)
      if(!directed.insert({e[k], e[(k + 1) % n]}).second) return false;
  }
  return true;
}

/// Signed area of a planar mesh (z ignored).
inline double signed_area(const quadflow::MixedMesh &m)
{
  double a = 0.;
  for(const auto &e : m.elements) {
    const int n = quadflow::corner_count(e);
    for(int k = 0; k < n; k++) {
      const auto &p = m.points[e[k]], &q = m.points[e[(k + 1) % n]];
      a += 0.5 * (p.x() * q.y() - p.y() * q.x());
    }
  }
  return a;
}

}  // namespace fixtures
