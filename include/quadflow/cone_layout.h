// include/quadflow/cone_layout.h: the lateral face of a cone cut open along its seam, in the
// developed plane (distance to the apex, angle about it), split into sectors that tri3 meshes:
// the apex gets one quad per sector, each sector one node of valence 3.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <vector>

namespace quadflow {

/// Where the rim is cut into k sectors: k + 1 positions from 0 to n, each sector of an even
/// number of rim segments (tri3's rim side is twice a chord), at the rim nodes nearest equal
/// angles. k starts at the angle at the apex over about 85 degrees (at least 2, at most 6) and
/// grows until every sector fits: its half rim shorter than the seam (tri3's other sides), and
/// no sector around more than 53% of the whole angle (two sectors of 160 and 200 degrees on a
/// rim of 18 segments folded the apex quad). Empty when no k up to n / 2 fits.
/// @param[in] psi             #n+1 the rim nodes' angles about the apex along the rim, from 0,
///                            ascending; psi[n] is the whole angle along the rim
/// @param[in] apex_angle      the whole angle seen on a curve close to the apex (a dome's
///                            smooth pole: 2 pi there, less along its rim)
/// @param[in] seam_segments   the seam's segments, from the rim to the apex
std::vector<int> cone_cuts(const std::vector<double> &psi, double apex_angle,
                           int seam_segments);

}  // namespace quadflow
