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

}  // namespace quadflow
