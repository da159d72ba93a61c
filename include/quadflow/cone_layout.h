// include/quadflow/cone_layout.h: the lateral face of a cone cut open along its seam, in the
// developed plane (distance to the apex, angle about it), split into sectors that tri3 meshes:
// the apex gets one quad per sector, each sector one node of valence 3.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "quadflow/pattern.h"
#include "quadflow/pattern_mesh.h"

namespace quadflow {

/// Where the rim is cut into k sectors: k + 1 positions from 0 to n, each sector of an even
/// number of rim segments (tri3's rim side is twice a chord), at the rim nodes nearest equal
/// angles. k starts at the angle at the apex over about 85 degrees (at least 2, at most 6) and
/// grows until every sector fits: its half rim shorter than the seam (tri3's other sides), and
/// no sector around more than half the whole angle: the apex quad of a sector past half the
/// turn has its three other nodes more than 180 degrees apart around the axis and folds (two
/// sectors of 160 and 200 degrees on a rim of 18 segments; Cone_1.brep at size 18.5, a rim of
/// 34 cut 16 and 18, SICN -0.83, the surface then left to Frontal-Delaunay with 4 triangles).
/// Empty when no k up to n / 2 fits.
/// @param[in] psi             #n+1 the rim nodes' angles about the apex along the rim, from 0,
///                            ascending; psi[n] is the whole angle along the rim
/// @param[in] apex_angle      the whole angle seen on a curve close to the apex (a dome's
///                            smooth pole: 2 pi there, less along its rim)
/// @param[in] seam_segments   the seam's segments, from the rim to the apex
std::vector<int> cone_cuts(const std::vector<double> &psi, double apex_angle,
                           int seam_segments);

/// A cone's lateral face developed: its rim nodes' distances to the apex and angles about it,
/// and what maps a developed point back into the parameter plane (the plane squeezes the apex
/// into a line, so points are placed along the generatrices, not by a map of the plane).
struct ConeDevelopment {
  std::vector<double> rho;              ///< #n+1 each rim node's distance to the apex
  std::vector<double> psi;              ///< #n+1 its angle about the apex along the rim, from 0
  std::vector<Eigen::Vector2d> rim_uv;  ///< #n+1 its (u, v), the periodic one unwrapped
  int periodic = 0;                     ///< the periodic parameter (0: u, 1: v)
  double apex_q = 0.;                   ///< the apex's value of the other parameter
};

/// Sets cone.rho and cone.psi from the rim's positions (rim[n] = rim[0]); why not, or "": a rim
/// node at the apex, a flat apex (no angle along the rim).
/// @param[in] apex  the apex's position
/// @param[in] rim   #n+1 the rim nodes' positions, from the seam around and back to it
std::string develop_cone_rim(const Eigen::Vector3d &apex, const std::vector<Eigen::Vector3d> &rim,
                             ConeDevelopment &cone);

/// The (u, v) of a developed point: on the generatrix at its angle (interpolated between the
/// rim nodes either side), at its distance r over the rim's distance there of the way from the
/// apex's parameter to the rim's (clamped to the rim and the apex).
Eigen::Vector2d cone_uv(const ConeDevelopment &cone, double r, double angle);

/// Whether the face cut open along its seam runs clockwise in (u, v) in the sectors' order (the
/// quads must then be turned to face as Su x Sv does).
/// @param[in] seam_uv  #R+1 the seam's (u, v) from the rim to the apex, either parametric curve
bool cone_sectors_reversed(const ConeDevelopment &cone,
                           const std::vector<Eigen::Vector2d> &seam_uv);

/// Sector i of a cone cut at cut (cone_cuts) laid out with tri3: apex, down line i, along the
/// rim, up line i + 1 (or the other way round when reversed), placed by a harmonic map in the
/// developed plane and mapped back by cone_uv.
struct ConeSector {
  PatternMesh mesh;                 ///< boundary nodes first, in the order above
  std::vector<Eigen::Vector2d> uv;  ///< the interior nodes' (u, v), from mesh.boundary_nodes on
  std::string why;                  ///< empty, or why tri3 does not take the sector
};

/// @param[in] tri3       the catalogue's tri3
/// @param[in] cut        k + 1 rim positions (cone_cuts)
/// @param[in] i          the sector, 0 <= i < k
/// @param[in] reversed   cone_sectors_reversed
/// @param[in] developed  k + 1 radial lines at the cuts, each R + 1 developed points (distance,
///                       angle) from the rim (0) to the apex (R)
ConeSector cone_sector(const Pattern &tri3, const ConeDevelopment &cone,
                       const std::vector<int> &cut, int i, bool reversed,
                       const std::vector<std::vector<Eigen::Vector2d>> &developed);

}  // namespace quadflow
