// include/quadflow/ring_layout.h: a face with one hole (or a tube cut open along its seam) cut
// into four-sided sectors between its two loops: where the lines between sectors end, how many
// segments they get, and the pattern of each sector (seed, Section 3: quad4, or quad4-u with
// its U on the longer arc).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "quadflow/chord_quantizer.h"
#include "quadflow/pattern.h"

namespace quadflow {

/// Where the k lines between the sectors of a ring end. Sector j has the outer arc
/// [outer[j], outer[j+1]] and the inner arc [inner[j], inner[j+1]]; positions run on the loops
/// repeated (a position p stands for p mod the loop's node count), outer[k] = outer[0] + No and
/// inner[k] = inner[0] + Ni.
struct SectorEnds {
  std::vector<int> outer;  ///< k + 1 positions on the outer loop, ascending
  std::vector<int> inner;  ///< k + 1 positions on the hole, ascending
  std::string why;         ///< empty, or why the face cannot be cut so
};

/// The sectors of a face with one hole, both loops counter-clockwise in the parameter plane
/// and neither with a node twice. The lines start at the outer loop's corners, or at k nodes
/// spread along it when it has fewer than 3 (k = No / 4 and Ni / 4 clamped to [3, 8]), and end
/// at the hole's node nearest in angle about the hole's centre; each sector's two arcs differ
/// by an even count (so that quad4-u can take it) and every inner arc but the last has at
/// least 3 segments, except when both loops have as many nodes (then each inner arc is as
/// long as its outer one: quad4 grids).
/// @param[in] outer_uv       #No >= 3 outer loop points
/// @param[in] outer_corners  its convex corners, positions ascending
/// @param[in] inner_uv       #Ni >= 3 hole points
SectorEnds ring_sector_ends(const std::vector<Eigen::Vector2d> &outer_uv,
                            const std::vector<int> &outer_corners,
                            const std::vector<Eigen::Vector2d> &inner_uv);

/// Splits each sector whose arcs differ by d (even) into min(d / 2, shorter arc / 3) sectors
/// (at least one), the difference spread so that each takes a single U (chord s_U = 1) where
/// the arcs are long enough. outer and inner as in SectorEnds, arcs of even differences.
void spread_sector_differences(std::vector<int> &outer, std::vector<int> &inner);

/// Segments across a ring's sectors: the mean length of the lines between them over the mean
/// boundary segment, rounded, at least 2 (quad4-u needs two layers), or 1 when the loops have
/// as many nodes (every sector a quad4 grid).
/// @param[in] outer_xyz, inner_xyz  the loops' points in space, in loop order
/// @param[in] ends                  the sectors (before spread_sector_differences)
int ring_cross_segments(const std::vector<Eigen::Vector3d> &outer_xyz,
                        const std::vector<Eigen::Vector3d> &inner_xyz, const SectorEnds &ends);

/// How one sector is meshed. Its boundary runs along the outer arc, up the next line, back
/// along the inner arc and down the line before: sides {outer arc, cross, inner arc, cross}.
struct SectorPattern {
  const Pattern *pattern = nullptr;  ///< quad4 when the arcs agree, quad4-u otherwise
  std::vector<int> sides;            ///< the pattern's four side counts, from its side 1
  int start = 0;                     ///< the boundary position where the pattern's side 1 starts
  ChordSolution chords;              ///< NoSolution when no pattern takes the sector
};

/// The pattern of a sector: quad4 when its arcs have as many segments, quad4-u otherwise,
/// turned so that its U lies on the longer arc.
/// @param[in] grid, u    the catalogue's quad4 and quad4-u
/// @param[in] outer_arc  segments along the outer arc
/// @param[in] cross      segments along each line between sectors
/// @param[in] inner_arc  segments along the inner arc
SectorPattern sector_pattern(const Pattern &grid, const Pattern &u, int outer_arc, int cross,
                             int inner_arc);

}  // namespace quadflow
