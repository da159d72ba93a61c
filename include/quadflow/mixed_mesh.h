// include/quadflow/mixed_mesh.h: the mesh of one surface as the finishing stages see it.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// A quad-dominant surface mesh: triangles and quadrangles over shared nodes.
/// Elements are consistently oriented (each interior edge is used once in each direction).
struct MixedMesh {
  /// #N node positions in space
  std::vector<Eigen::Vector3d> points;
  /// #N surface parameters of the nodes (may be empty when the stage needs none)
  std::vector<Eigen::Vector2d> params;
  /// #E elements: four node indices, or three and -1 in the last slot for a triangle
  std::vector<std::array<int, 4>> elements;
  /// #N flags: a locked node never moves (nodes on curves and points of the surface)
  std::vector<char> locked;
  /// #N unit normals of the surface at the nodes (may be empty; either side: the side the
  /// elements face is taken)
  std::vector<Eigen::Vector3d> normals;
};

/// Number of corners of an element: 3 or 4.
inline int corner_count(const std::array<int, 4> &e) { return e[3] < 0 ? 3 : 4; }

/// The directed edge a -> b of a mesh as one integer (a hash map's key).
inline std::uint64_t edge_key(int a, int b)
{
  return (std::uint64_t)(std::uint32_t)a << 32 | (std::uint32_t)b;
}

/// The edge a - b whichever way it runs, as one integer.
inline std::uint64_t undirected_edge_key(int a, int b)
{
  return edge_key(std::min(a, b), std::max(a, b));
}

/// Number of triangles of a mesh.
inline int triangle_count(const MixedMesh &mesh)
{
  int n = 0;
  for(const auto &e : mesh.elements) n += corner_count(e) == 3;
  return n;
}

}  // namespace quadflow
