// quadflow - the all-quad finish and the smoother, applied to a surface Gmsh
// has meshed
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_FINISH_H
#define QUADFLOW_FINISH_H

#include <array>
#include <string>
#include <vector>

class GFace;
class MVertex;

// What quadflowFinishSurface changed, to put it back
struct QuadflowFinishUndo {
  std::vector<MVertex *> nodes; // interior nodes, with their former positions
  std::vector<std::array<double, 5>> positions; // x, y, z, u, v
  bool elementsChanged = false;
  std::vector<std::array<MVertex *, 4>>
    elements; // former elements (nullptr: triangle)
  std::vector<MVertex *>
    removed; // interior nodes the finish removed, not yet deleted
  std::vector<MVertex *> added; // nodes of the chords the finish added
};

struct QuadflowFinishReport {
  int trianglesBefore = 0; // triangles of the mesh the method left
  int mergedPairs = 0; // triangle pairs turned into quads
  int chords = 0; // pairs joined by a chord of new nodes instead
  int nodesAdded = 0; // the chords' nodes
  int trianglesLeft = 0; // triangles no partner was found for
  int cornersRepaired = 0; // elements re-split at a flat corner on the boundary
  int nodesRemoved = 0; // interior nodes of two quads only, removed
  int patches = 0; // patches the smoother smoothed
  int patchesRejected = 0; // and undid because they made the patch worse
  int polishedNodes = 0; // nodes the polish moved
  double minBefore = 0., minAfter = 0.; // smallest corner scaled Jacobian
  double seconds = 0.;
  bool outOfTime = false; // the time budget ran out before the finish was done
  std::string error; // why the finish did nothing, if it did nothing
};

// Turns the triangles of the surface's mesh into quads (pairs joined along dual
// paths, keeping every node and the boundary, or where no walk gets through, by
// a chord of new nodes), then smooths the mesh with quadflow's Winslow smoother
// on the CAD surface (smooth, which also repairs flat boundary corners and
// nodes of two quads), then raises its worst elements node by node (polish,
// quadflow::polish_worst_elements). With neither removeTriangles nor smooth,
// the elements stay as they are. Nodes on curves and points stay. Changes gf's
// elements and the positions and parameters of its interior nodes in place.
// timeBudget: seconds (0: no limit); once spent, no further triangle pair is
// joined, no further patch smoothed and no further node polished (outOfTime in
// the report).
QuadflowFinishReport quadflowFinishSurface(GFace *gf, bool removeTriangles,
                                           bool smooth, bool polish,
                                           QuadflowFinishUndo &undo,
                                           double timeBudget = 0.);

// Puts back the mesh quadflowFinishSurface changed.
void quadflowUndoFinish(GFace *gf, QuadflowFinishUndo &undo);

// Keeps what quadflowFinishSurface did: deletes the nodes it removed.
void quadflowKeepFinish(QuadflowFinishUndo &undo);

#endif
