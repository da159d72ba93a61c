// include/quadflow/mesh_orientation.h: a surface's mesh made an oriented manifold before the
// stages that need one (triangle removal, smoothing): elements listed backwards reversed, and
// the doubled triangles Gmsh's periodic meshers leave at a cone's apex removed.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <string>
#include <vector>

#include "quadflow/mixed_mesh.h"

namespace quadflow {

/// Reverses the node order of elements so that every interior edge is used once in each
/// direction, in each connected component keeping the orientation most of its elements had
/// (a mesher can leave a few elements listed backwards).
/// @param[in,out] elements  four node indices, or three and -1 for a triangle
/// @param[out]    error     why it could not (an edge of three elements or more, or a
///                          component that cannot be oriented); elements are then unchanged
/// @return the number of elements reversed
int orient_consistently(std::vector<std::array<int, 4>> &elements, std::string &error);

/// A "pillow": one triangle listed twice, over the same three nodes, glued on an edge b-c
/// that two other elements share already, with its third node a in no other element. Gmsh's
/// periodic meshers leave one at a cone's apex: the quad next to it cuts the tip off below
/// the apex, and the pillow is what still reaches the apex. The pillow is removed and the
/// quad on either side of b-c that makes the better pair is split in two through a,
/// (b, x, y, c) -> (a, b, x, y) and (a, y, c, b), so the apex is in the mesh again and the
/// mesh is a manifold. Returns the pillows removed (the elements before, in original, when
/// there is one); any other repeated element is left for the manifold check to report.
/// @param[out] original  the elements before, when a pillow was removed
int remove_pillows(MixedMesh &mesh, std::vector<std::array<int, 4>> &original);

}  // namespace quadflow
