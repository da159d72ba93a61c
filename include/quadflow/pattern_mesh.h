// include/quadflow/pattern_mesh.h: the quad mesh of a pattern refined by its chord counts.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

#include "quadflow/pattern.h"

namespace quadflow {

/// A pattern's layout with each quad turned into an a x b grid (a, b: the subdivisions of
/// the two chords crossing it). Nodes [0, boundary_nodes) are the boundary loop in order,
/// counter-clockwise, from the start of side 1: side i has N_i = sum_j w_ij s_j of its edges.
struct PatternMesh {
  int boundary_nodes = 0;
  int node_count = 0;
  std::vector<std::array<int, 4>> quads;  ///< #Q by 4 node ids, counter-clockwise
  std::vector<int> layout_node;           ///< #V: the node of each layout vertex
};

/// The refined mesh of a completed pattern.
/// @param[in] p  a completed pattern
/// @param[in] s  #c chord subdivisions, each >= 1
PatternMesh pattern_mesh(const Pattern &p, const std::vector<int> &s);

/// Positions of every node of a pattern mesh, the boundary fixed and each interior node at
/// the mean of its neighbours along edges (a discrete harmonic map, Tutte's embedding: valid
/// when the boundary polygon is convex).
/// @param[in] mesh      the mesh
/// @param[in] boundary  #boundary_nodes positions of the boundary nodes
/// @return #node_count positions
std::vector<Eigen::Vector2d> harmonic_positions(const PatternMesh &mesh,
                                                const std::vector<Eigen::Vector2d> &boundary);

/// Transfinite (Coons) interpolation of a structured grid from its four sides: the interior
/// node (i, j), 0 < i < N, 0 < j < M, at
///   (1 - t) bottom_i + t top_i + (1 - s) left_j + s right_j - (the bilinear corner terms),
/// with s = i / N and t = j / M.
///          top[0] ......... top[N]
///   left[M]  |               |  right[M]
///   left[0]  |               |  right[0]
///          bottom[0] ...... bottom[N]
/// @param[in] bottom, top  #N+1 points each, from the left side to the right side
/// @param[in] left, right  #M+1 points each, from the bottom to the top; the corners must
///                         agree (bottom[0] = left[0] and so on)
/// @return (N-1) (M-1) points, row by row from the bottom (index (j - 1) (N - 1) + i - 1)
std::vector<Eigen::Vector2d> transfinite_interior(const std::vector<Eigen::Vector2d> &bottom,
                                                  const std::vector<Eigen::Vector2d> &top,
                                                  const std::vector<Eigen::Vector2d> &left,
                                                  const std::vector<Eigen::Vector2d> &right);

}  // namespace quadflow
