// include/quadflow/pattern.h: a quad layout of a disk with corners (seed, Section 3, Figure 2).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// A pattern: a coarse quad layout of a disk, its boundary loop with m convex corners, and its
/// chords (the dual loops of the layout). Between two successive corners lies a side; when the
/// layout is refined with s_j subdivisions across chord j, side i gets
/// N_i = sum_j w_ij s_j segments, w_ij counting the boundary edges of side i that chord j
/// crosses (0, 1, or 2 for a chord that starts and ends on the side).
///
///        3 ---- 2      points: the layout's vertices, drawn in the plane (the drawing gives
///        |      |      the relative widths of the chords, and nothing else)
///        |  q0  |      boundary: the loop, counter-clockwise; corners: positions in it
///        |      |      quads: counter-clockwise, like the boundary
///        0 ---- 1
struct Pattern {
  std::string name;    ///< unique in a catalogue, e.g. "tri3"
  std::string source;  ///< where the layout comes from
  std::vector<Eigen::Vector2d> points;   ///< #V layout vertices, drawn in the plane
  std::vector<int> boundary;             ///< #B vertex ids of the boundary loop, ccw
  std::vector<int> corners;              ///< #m positions in boundary, ascending (m may be 0)
  std::vector<std::array<int, 4>> quads; ///< #Q layout quads, vertex ids, ccw

  // Derived by complete_pattern:
  int chord_count = 0;                   ///< c
  std::vector<std::vector<int>> w;       ///< #sides by c: w_ij; #sides = max(m, 1)
  std::vector<std::array<int, 4>> quad_edge_chord;  ///< #Q by 4: the chord crossing edge
                                                    ///< quads[q][k] -> quads[q][k+1]
  std::vector<double> chord_width;       ///< c: mean drawn length of the layout edges chord j
                                         ///< crosses, over the mean drawn boundary edge
  int irregular = 0;                     ///< interior layout vertices of valence other than 4
  std::vector<int> boundary_irregular;   ///< boundary vertices between corners in 3 quads
  std::vector<int> side_start;           ///< #sides: position in boundary where side i starts

  /// Number of sides: m, or 1 for a pattern without corners (its one side is the whole loop,
  /// from boundary[0]).
  int side_count() const { return corners.empty() ? 1 : (int)corners.size(); }
};

/// Why complete_pattern rejected a pattern.
struct PatternError {
  std::string message;  ///< empty: the pattern is valid
  int quad = -1;        ///< the quad the message is about, or -1
};

/// Checks a pattern and derives its chords, w_ij, chord widths and irregular vertices.
/// Checked: ids in range, quads of four distinct vertices, ccw and of positive drawn area,
/// every edge in one or two quads, interior edges used once in each direction (one
/// orientation), the edges used once forming exactly the boundary loop in its direction,
/// every vertex used, a disk (V - E + F = 1), corners in the loop in ascending order, each
/// corner in exactly one quad and every other boundary vertex in two (no flat or reflex
/// corner hides in the layout) or three (an irregular boundary vertex, listed in
/// boundary_irregular: a sliver's side too short for a layout without one).
/// Chords are numbered in the order they are first met on the boundary, walking side 1 from
/// its start, then the chords that never reach the boundary, in the order of the quads.
/// @param[in,out] p  the pattern as read; its derived fields are filled in when valid
/// @return an empty message when the pattern is valid
PatternError complete_pattern(Pattern &p);

/// The mirror image of a completed pattern (x -> -x), completed: the same layout for faces
/// whose sides come in the other order. Its name gets the suffix "~".
/// @param[out] error  when given, why the mirror image is not a valid pattern (empty when
///                    it is; a drawing at the limit of rounding can be valid one way only)
Pattern mirrored(const Pattern &p, PatternError *error = nullptr);

}  // namespace quadflow
