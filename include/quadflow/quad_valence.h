// include/quadflow/quad_valence.h: how far a quad mesh is from a regular grid, counted at its
// interior nodes (a node of a regular grid has 4 elements around it).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include "quadflow/mixed_mesh.h"

namespace quadflow {

/// The valence of a regular interior node of a quad mesh.
constexpr int kRegularValence = 4;

/// Interior nodes by valence (the number of elements around them).
struct ValenceCounts {
  int interior = 0;   ///< nodes not locked that an element uses
  int valence3 = 0;   ///< of them, with 3 elements around
  int valence5 = 0;   ///< with 5
  int other = 0;      ///< with any other number but 4

  /// Interior nodes whose valence is not kRegularValence.
  int irregular() const { return valence3 + valence5 + other; }
};

/// Counts the valences of the interior nodes (those not locked: nodes on curves and points are
/// the boundary's and are not counted), as compare.py counts them on a written mesh.
/// @param[in] mesh  any mixed mesh; locked may be empty (every used node is then interior)
ValenceCounts interior_valences(const MixedMesh &mesh);

}  // namespace quadflow
