// quadflow - fewer irregular vertices on the surfaces' quad meshes: Gmsh's
// cavity remeshing (QuadMeshingTools; Reberol et al. 2021, "Quasi-structured
// quadrilateral meshing in Gmsh - a robust pipeline for complex CAD models",
// section 3.4) on a copy of each all-quad surface's mesh, once every surface
// is meshed, kept where the core's rules say (quadflow::keep_topology,
// quadflow::select_topology_changes)
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_TOPOLOGY_H
#define QUADFLOW_TOPOLOGY_H

#include <map>
#include <vector>

#include "quadflow/mesh_statistics.h"
#include "quadflow/time_budget.h"

class GModel;

// Loads the quad patterns cavity remeshing uses, once per process (not
// thread-safe: from a serial pass). False when Gmsh was built without
// QuadMeshingTools.
bool quadflowPrepareTopology();

// What the pass did over a model: the surfaces it ran on, those whose mesh it
// changed, and their interior irregular vertices before and after (on the
// surfaces it ran on, changed or not).
struct QuadflowTopologyTotals {
  int surfaces = 0, kept = 0;
  int irregularBefore = 0, irregularAfter = 0;
  double seconds = 0.;
  std::vector<int> skipped; // not tried: the model's budget had run out
};

// How a pass of cavity remeshing runs
struct QuadflowTopologyPass {
  // each surface's floor from its own minimum alone (as if the model's were
  // 1), for a pass on some surfaces while others, poorer, may still be meshed
  // again (the subdivision's post-pass)
  bool ownFloor = false;
  // Gmsh's smoothing of the whole surface after each round of cavities that
  // changed it (patch 0019); each cavity is smoothed with its surroundings
  // either way, and the whole surface by quadflow's smoother after the pass.
  // Left out on the split surfaces whose frozen corners were repaired or kept
  // (smoothed already, and the same meshes without it on the 78 models of the
  // subdivision's benchmark at matched sizes, that pass 13.6 -> 4.8 s);
  // kept on the surfaces' own meshes, coarse or meshed again at the fine size,
  // where leaving it out changed what the pass removes and the mean SICN
  // (test_11551 0.862 -> 0.842; the coarse pass too: 13290 -> 13498 irregular
  // vertices, two models' min SICN more than 0.02 lower)
  bool faceSmoothing = true;
};

// Cavity remeshing on every surface of m that the dispatcher meshed (reports,
// by tag), all-quad, not periodic, not discrete (whole-face pattern meshes
// too), with interior irregular vertices: each in turn with each try of
// cavity remeshing (a boldness, with or without a floor for every cavity)
// until keep_topology takes one (the floor from the model's minimum SICN,
// topology_floor) and the mean rule could select it alone, one surface after
// the other; then the changes that keep the model's mean SICN within
// Mesh.QuadflowTopologyMeanLoss (select_topology_changes) are committed. The
// irregular vertices kept are those at the singularities of the guiding field
// on a surface (none when it was left out of it). Each surface's remeshing
// stops trying cavities after Mesh.QuadflowTimeBudget or when budget (the
// model's) runs out; the surfaces after that are skipped.
QuadflowTopologyTotals quadflowImproveTopology(
  GModel *m, const std::map<int, quadflow::SurfaceMeshReport> &reports,
  const quadflow::TimeBudget &budget, const QuadflowTopologyPass &pass = {});

#endif
