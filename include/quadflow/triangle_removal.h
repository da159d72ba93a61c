// include/quadflow/triangle_removal.h: an all-quad mesh from a quad-dominant one, keeping
// every node and every boundary edge.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <string>
#include <vector>

#include "quadflow/mixed_mesh.h"

namespace quadflow {

/// The sine at or below which a corner on three locked nodes is repaired (about 163
/// degrees, or reflex): no smoother can move it.
inline constexpr double kRepairCornerSine = 0.3;

/// Settings of remove_triangles.
struct TriangleRemovalOptions {
  double time_budget = 0.;  ///< seconds (0: none): once spent, no further walk or chord is
                            ///< started; the triangles not yet paired stay
  double repair_sine = kRepairCornerSine;  ///< corners repaired before the walks, as
                                           ///< repair_frozen_corners does
};

/// The sine that a corner between two chords of a circle arc has after each chord is split
/// into `splits` equal ones, when before it is coarse_sine: the angle between chords that
/// each span an arc of angle a is pi - a, so the turn at the corner, a, is divided by the
/// split. A corner that a mesh kept (a sine above kRepairCornerSine) has after the split of
/// its chords in two a sine above corner_sine_after_split(kRepairCornerSine, 2), 0.1518.
double corner_sine_after_split(double coarse_sine, double splits);

/// What remove_triangles did.
struct TriangleRemovalReport {
  int triangles_before = 0;  ///< triangles in the input
  int merged_pairs = 0;      ///< pairs of triangles turned into one quad each
  int moves = 0;             ///< quads a triangle was moved across (each a local re-split)
  int chords = 0;            ///< pairs the walks could not merge, joined by a chord of new
                             ///< nodes instead (or split into five quads)
  int nodes_added = 0;       ///< new free nodes (chords, five-quad splits), appended to
                             ///< mesh.points
  int triangles_left = 0;    ///< triangles no other triangle could be paired with
  int corners_repaired = 0;  ///< elements re-split because a corner on three locked nodes
                             ///< was nearly flat or reflex
  std::vector<int> nodes_removed;  ///< interior nodes of two quads only, removed (the two
                                   ///< quads merged); no element refers to them any more
  int reoriented = 0;        ///< elements listed backwards against their neighbours, reversed
                             ///< first (in each connected part the majority's orientation)
  int pillows = 0;           ///< triangles listed twice at a node no other element uses (a
                             ///< cone's apex), removed and the node put back by splitting a
                             ///< neighbouring quad in two
  bool out_of_time = false;  ///< the time budget ran out with triangles left to pair
  std::string error;         ///< not empty when the input was not a manifold mesh that can
                             ///< be oriented; the mesh is then left unchanged
};

/// Pairs the triangles of a mesh and turns each pair into one quad. The triangles of a pair
/// are joined by a shortest path of quads in the dual graph (across interior edges); the
/// first triangle walks along it, each step re-splitting the pentagon it forms with the
/// next quad into a quad and a triangle on the far side, until it meets the second one and
/// the two merge. Of the two ways to split a pentagon, the one whose elements have the
/// better shape (scaled Jacobian against the pentagon's normal) is taken; the smoother is
/// expected to run afterwards. The walks add and move no node, and the edges of the
/// boundary stay. A triangle no walk could pair (every path blocked, typically in a strip one
/// element wide or by a corner too flat to keep) is then joined to the nearest other triangle
/// by a chord of new free nodes along a path of quads: a node on each edge crossed, each
/// quad crossed split into two quads (straight through) or three around a new node at its
/// centre (a turn), each of the two triangles a quad with the chord's node as fourth corner.
/// Two touching triangles with no such path become five quads (a quad inside their
/// quadrilateral, four around it). New nodes are appended to points (params, normals and
/// locked too, when given) at the middle of what they split: the caller projects them on the
/// surface and smooths. A connected component whose boundary has an odd number of edges keeps one
/// triangle. A walk never creates a corner whose three nodes are locked and whose sine is
/// at most 0.1; before the walks, each element with such a corner of sine at most
/// options.repair_sine (0.3: an angle above about 163 degrees, or reflex: no smoother can
/// move it) is merged with a neighbour and split again by a new edge from that corner,
/// without adding a triangle;
/// a quad for which no neighbour allows that (each with such a corner of its own) becomes
/// five quads, a quad inside it and four around, with four new free nodes.
/// After the walks, an unlocked node left in exactly two quads (which no position of the node
/// can make both valid) is removed and its two quads merged: the only nodes removed. When the
/// merged quad would have a corner on three locked nodes of sine at most 0.1, it is split
/// into five quads instead, as two touching triangles are.
/// Elements listed backwards against their neighbours are first reversed.
/// @param[in,out] mesh  a manifold mesh that can be oriented (points and elements are used)
/// @param[in] options   settings
/// @return counts; mesh.elements holds the new elements
TriangleRemovalReport remove_triangles(MixedMesh &mesh,
                                       const TriangleRemovalOptions &options = {});

/// remove_triangles without the walks: re-splits each element with a corner on three locked
/// nodes whose sine is at most repair_sine, then removes unlocked nodes of two quads (or
/// splits their quads into five, as remove_triangles does; new nodes are appended).
/// @param[in,out] mesh      a manifold mesh that can be oriented (reoriented first);
///                          unchanged if it is not
/// @param[in] repair_sine   the sine at or below which a corner is repaired
/// @return the counts and the nodes removed (merged_pairs stays 0)
TriangleRemovalReport repair_frozen_corners(MixedMesh &mesh,
                                            double repair_sine = kRepairCornerSine);

}  // namespace quadflow
