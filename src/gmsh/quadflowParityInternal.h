// quadflow - what the parity pass (quadflowParity.cpp) and the thin bands
// before it (quadflowThinBands.cpp) share: curves and how they may change.
// Internal to the adapter.
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_PARITY_INTERNAL_H
#define QUADFLOW_PARITY_INTERNAL_H

class GEdge;
class GFace;

namespace qfparity {

  // The curve whose mesh a periodic copy takes (the curve itself if none)
  GEdge *masterOf(GEdge *ge);
  // Curves quadflow may not re-mesh: the user fixed them, they come from
  // another mesher, another surface's mesh depends on them, or they have no
  // parametrization to put new nodes on
  bool isLocked(GEdge *ge);
  // The segments the size field asks of a curve, at least Gmsh's own floor
  double targetSegments(GEdge *ge);
  // Re-meshes a curve with exactly segments segments, nodes placed by the size
  // field
  void remeshCurve(GEdge *ge, int segments);

} // namespace qfparity

#endif
