// include/quadflow/quality_polisher.h: raises the worst elements of a surface mesh, one free
// node at a time, by the measure Gmsh reports (minSICN).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include "quadflow/mixed_mesh.h"
#include "quadflow/surface_smoother.h"

namespace quadflow {

/// Settings of polish_worst_elements.
struct PolishOptions {
  double target = 0.5;     ///< the free nodes of elements measuring below this are moved
  int max_sweeps = 12;     ///< passes over those elements, at most
  double time_budget = 0.; ///< seconds (0: none); once spent, the nodes stay where they are
};

/// What polish_worst_elements did.
struct PolishReport {
  double min_before = 0.;  ///< smallest inverse_condition_number over the elements
  double min_after = 0.;
  int sweeps = 0;
  int moves = 0;           ///< node moves kept
  int nodes_moved = 0;     ///< distinct nodes that moved
  bool out_of_time = false;
};

/// The Winslow smoother evens a mesh out; this raises its minimum. The free nodes of each
/// element below options.target, worst element first, are moved one at a time to maximize the
/// smallest inverse_condition_number (Gmsh's minSICN) of the elements around the node: a
/// compass search in the node's tangent plane, then the point projected onto the surface from
/// the node's own parameters. A move is kept only if the projected point measures better, so
/// no element ever gets below the smallest it was, and the minimum over the mesh never falls.
/// Elements are measured against the surface normal (facing_normals, element_normal).
/// @param[in,out] mesh  points, params (one per node), elements, locked (locked nodes stay)
/// @param[in] surface   projection and normal
/// @param[in] options   settings
/// @return the minimum before and after; mesh.points and mesh.params hold the result (the
///         mesh is left as it is when params or locked do not have one entry per point)
PolishReport polish_worst_elements(MixedMesh &mesh, const SurfaceGeometry &surface,
                                   const PolishOptions &options = PolishOptions());

}  // namespace quadflow
