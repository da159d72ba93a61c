// quadflow - quad patterns on disk-like CAD surfaces (seed, Section 3)
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_PATTERNS_H
#define QUADFLOW_PATTERNS_H

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "quadflow/surface_shape.h"

class GEdge;
class GEdgeLoop;
class GFace;
class GModel;
class GPoint;
class MVertex;

// The method name of a surface a pattern meshed begins with this, then the
// pattern's name ("pattern quad4", "pattern periodic grid (tube)", ...)
constexpr const char *kPatternMethodPrefix = "pattern ";

// Whether a surface's method name is a whole-face pattern's
inline bool quadflowIsPatternMethod(const std::string &method)
{
  return method.rfind(kPatternMethodPrefix, 0) == 0;
}

// The quads a pattern mesher made for a surface, as a value: the interior
// nodes it made, in the order it made them (Gmsh nodes of the surface, deleted
// with the value unless handed over), and the quads on them and on the
// boundary's own nodes. The surface itself is given nothing.
class QuadflowPatternQuads {
public:
  QuadflowPatternQuads() = default;
  QuadflowPatternQuads(const QuadflowPatternQuads &) = delete;
  QuadflowPatternQuads &operator=(const QuadflowPatternQuads &) = delete;
  ~QuadflowPatternQuads() { clear(); }
  // a new interior node of gf at g, or nullptr when g failed
  MVertex *addNode(GFace *gf, const GPoint &g);
  // the quad a b c d, unless two of its corners are one node (a side of one
  // segment on a closed curve folds a cell onto itself)
  bool addQuad(MVertex *a, MVertex *b, MVertex *c, MVertex *d);
  // the nodes made deleted, the quads forgotten
  void clear();
  const std::vector<std::array<MVertex *, 4>> &quads() const { return _quads; }
  // the nodes made, handed over to the caller, who owns them from now on
  std::vector<MVertex *> releaseNodes();

private:
  std::vector<MVertex *> _nodes;
  std::vector<std::array<MVertex *, 4>> _quads;
};

// What quadflowMeshWithPattern found and did.
struct QuadflowPatternAttempt {
  bool meshed = false; // quads holds the pattern's mesh (not yet smoothed)
  std::shared_ptr<QuadflowPatternQuads> quads; // when meshed
  std::string pattern; // the pattern's name, when meshed
  int corners = -1; // convex corners found, -1 when the surface is not a disk
  bool candidate = false; // a disk with at most quadflow::kMostDiskCorners
                          // corners, all convex: a pattern may fit
  int flattened = 0; // convex corners the pattern takes as flat boundary nodes
  bool untried = false; // a layout of more than 5 corners, or corners taken as
                        // flat: it competes with the fallback chain
  std::vector<int> sides; // segments between successive corners
  std::string reason; // why no pattern was applied, when not meshed
};

// The kind of surface gf is for the patterns (quadflow::classify_surface on
// its boundary loops, curves by their tags): the one classification that the
// prediction, the pattern meshers and the parity pass read.
quadflow::SurfaceShape quadflowSurfaceShape(GFace *gf);

// The corners of one of gf's boundary loops from the CAD alone (no mesh
// needed): the turns where its curves meet, measured in the surface's tangent
// plane (quadflow::corner_kind). False when the loop cannot be read so.
bool quadflowLoopCorners(GFace *gf, const GEdgeLoop &loop,
                         quadflow::LoopCorners &corners);

// A tube's two circles, each one curve (quadflow::tube_circles): false for any
// other surface.
bool quadflowTubeCircles(GFace *gf, GEdge *&a, GEdge *&b);

// Meshes gf, whose boundary curves are meshed, with the pattern of its kind
// (quadflowSurfaceShape; nothing embedded, not a periodic copy) into the
// attempt's quads, gf itself given no node or element: a disk with at
// most five convex corners, only convex ones, gets the best pattern of
// quadflow's catalogue for its side counts; a ring, sectors; a tube or a
// torus, a structured grid; a cone, tri3 sectors; a whole round sphere, a
// cubed sphere. Boundary nodes are the curves' own (a sphere's seam is meshed
// again); a disk's interior nodes are placed by a discrete harmonic map in the
// surface's parameter plane, on the surface. The search of a disk's pattern
// stops after seconds (0: no limit) with the best match found by then, if any.
QuadflowPatternAttempt quadflowMeshWithPattern(GFace *gf, double seconds = 0.);

// Whether every quadflow surface of the model will most likely be meshed by a
// pattern, a structured grid or sectors (from the CAD alone, before any mesh):
// then quadflow needs no guiding field for Packing of Parallelograms. surfaces:
// how many quadflow surfaces.
bool quadflowPatternsForEverySurface(GModel *m, int &surfaces);

// Whether gf will most likely be meshed by a pattern, a structured grid or
// sectors, judged from the CAD alone (the per-surface test of
// quadflowPatternsForEverySurface).
bool quadflowLikelyPattern(GFace *gf);

// Error messages of the built-in catalogue (empty when every pattern file is
// valid), and the number of patterns it holds, mirror images included.
const std::vector<std::string> &quadflowPatternErrors();
int quadflowPatternCount();

#endif
