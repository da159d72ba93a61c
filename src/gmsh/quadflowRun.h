// quadflow - what one run of quadflow (one call of Gmsh's Mesh2D) has done so
// far, as a value that lives from the global pre-pass to the post-pass
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_RUN_H
#define QUADFLOW_RUN_H

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "quadflowHooks.h"
#include "quadflowParity.h"
#include "quadflowUserSettings.h"
#include "quadflow/mesh_statistics.h"
#include "quadflow/surface_finish.h"
#include "quadflow/time_budget.h"

// Patterns over a run: surfaces that could take one (disks with at most 5
// convex corners, tubes, rings, cones, spheres), those meshed with one, kept,
// and why candidates got none.
struct QuadflowPatternTotals {
  int candidates = 0, meshes = 0, kept = 0;
  double minSICN = 1., sumSICN = 0.; // over the elements of kept ones
  int elements = 0, belowTarget = 0; // ... and those below the option
  int flattened = 0; // kept ones with convex corners taken as flat
  std::map<std::string, int> misses;
};

// The guiding field of one GenerateMesh: built before the 1D mesh, read by
// every surface of the Mesh2D that follows. Made anew by each
// QuadflowGuidingFieldScope.
struct QuadflowGuidingField {
  bool building = false; // the background mesh is being made right now
  bool globalQuadflow = false; // for a model whose Mesh.Algorithm is quadflow
  double seconds = 0.;
  std::set<int> leftOut; // surfaces left out of its background mesh, by tag
};

// One call of Mesh2D: made by quadflowBeforeMesh2D, reported and ended by
// quadflowAfterMesh2D. Written by the serial passes, and by the surfaces
// (quadflowMeshSurface) under the lock.
struct QuadflowRun {
  // modelBudget: Mesh.QuadflowModelTimeBudget, counted from here (0: none)
  explicit QuadflowRun(double modelBudget = 0.) : budget(modelBudget) {}
  std::mutex lock;
  const quadflow::TimeBudget budget;
  // surfaces cut short by the model's budget (not by their own), by tag
  std::set<int> cutByModelBudget;
  double paritySeconds = 0.;
  QuadflowParityReport parity;
  int repairs = 0; // parity repairs between passes so far
  // surfaces found with an odd boundary in this pass, by tag: their boundary
  // segment count
  std::map<int, int> oddBoundaries;
  int threads = 1; // the size of the thread team that meshed surfaces
  // surfaces being meshed right now, and the most at once: evidence that they
  // ran in parallel, which the team size is not
  std::atomic<int> meshing{0}, mostAtOnce{0};
  double surfacesStart = 0.;
  std::map<int, quadflow::SurfaceMeshReport> reports; // by tag, the last
  std::map<int, int> refineRequests; // by tag: curve refinements granted
  quadflow::FinishTotals finished;
  QuadflowPatternTotals patterns;
  // the first pass over the surfaces changes no curve (released by
  // quadflowBetweenMesh2DPasses)
  QuadflowKeptCurves keptCurves;
  // boundary recovery's curve splits capped per surface for the run
  QuadflowCappedCurveSplits cappedSplits;
  // transfinite surfaces recombined for this run (put back when it ends)
  std::unique_ptr<QuadflowRecombinedTransfinite> recombined;
};

// Makes run the one the per-surface hook reports to (quadflowMeshGFace; none
// when null) and returns the one it was: a post-pass that meshes surfaces
// again gives them a run of their own
std::unique_ptr<QuadflowRun>
quadflowReplaceRun(std::unique_ptr<QuadflowRun> run);

#endif
