// quadflow - the global parity pass on Gmsh's 1D mesh (seed, Section 2)
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_PARITY_H
#define QUADFLOW_PARITY_H

#include <map>
#include <set>
#include <vector>

class GEdge;
class GFace;
class GModel;

// What the pass did, for the log and the run summary.
struct QuadflowParityReport {
  int surfaces = 0; // quadflow surfaces with an equation
  int oddBefore = 0; // of which with an odd boundary before the pass
  int flipped = 0; // curves re-meshed with one segment more or less
  int oddAfter = 0; // surfaces still odd (locked curves)
  double cost =
    0.; // added relative deviation from the target sizes, summed over flips
  bool optimal =
    false; // cost proven minimal, given the surfaces left odd by rule
  int leftOddByRule =
    0; // surfaces left odd by the solver's rule (fewest free curves)
  double lowerBound = 0.;
  int remeshed = 0; // surfaces meshed already that must be meshed again
  int bands = 0; // thin bands whose two sides were given as many segments
  int method = 1; // the QuadflowParityMethod used
};

// Parity methods (Mesh.QuadflowParity)
enum QuadflowParityMethod {
  QUADFLOW_PARITY_NONE = 0, // leave the 1D mesh as it is
  QUADFLOW_PARITY_MIN_COST = 1, // minimum-cost flips (T-join, elimination)
  QUADFLOW_PARITY_SEED = 2, // the seed's elimination with greedy improvement
  QUADFLOW_PARITY_ALL_EVEN = 3 // make every free curve even
};

// Makes the boundary segment count of the given surfaces even, changing as few
// and as long curves as possible; re-meshes each flipped curve (and its
// periodic copies) with exactly one segment more or less, keeping the size
// field's node distribution, and restores every curve attribute afterwards.
// Surfaces touching a flipped curve lose their mesh (and are PENDING again).
// With splitOnly (the repair during 2D, when boundary recovery has split a
// segment since), a flipped curve instead gains one node in its longest
// segment, keeping all its nodes, periodic curves do not change, and changing a
// curve along a surface meshed already costs that surface's new mesh.
QuadflowParityReport
quadflowMakeBoundariesEven(const std::vector<GFace *> &faces, int method,
                           bool splitOnly = false);

// Gives both sides of each thin band among the surfaces as many segments: a
// face with one hole whose two loops are smooth, or a tube's two circles, less
// than 1.5 segments apart and with counts within 20% of each other. Re-meshes
// the sides' curves (the longest first) to the count between theirs closest to
// the size field's; bands is the number made equal. Sides of one curve each
// are tied (added to tie, the second following the first); the curves of
// other sides are returned, to be kept as they are. A curve belongs to one
// band at most; locked and periodic curves are left alone.
std::set<GEdge *> quadflowEqualizeThinBands(const std::vector<GFace *> &faces,
                                            int &bands,
                                            std::map<GEdge *, GEdge *> &tie);

// Number of boundary segments of a surface (a seam counts twice, embedded
// curves not at all)
int quadflowBoundarySegments(GFace *gf);

// Whether quadflow may not mesh a curve again: the user fixed its mesh
// (transfinite, extruded, none), another mesher made it (boundary layer,
// discrete, compound), a surface next to it is extruded or transfinite (its
// mesh is made from the curve's nodes), or it has no mesh or parametrization to
// put nodes on
bool quadflowCurveLocked(GEdge *ge);

// The curves of m that are a periodic copy of another, or have one: their mesh
// is the master's, so neither may be meshed again alone
std::set<GEdge *> quadflowPeriodicCurves(GModel *m);

// The same for surfaces: a periodic copy or the master of one, whose mesh may
// not be made again alone
std::set<GFace *> quadflowPeriodicSurfaces(GModel *m);

#endif
