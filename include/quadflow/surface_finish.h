// include/quadflow/surface_finish.h: the stages that follow a surface's meshing, on data: the
// triangle-free finish, Winslow smoothing on the surface and the polish of the worst elements.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <string>

#include "quadflow/mixed_mesh.h"
#include "quadflow/quality_polisher.h"
#include "quadflow/surface_smoother.h"
#include "quadflow/triangle_removal.h"

namespace quadflow {

/// Which stages finish_surface runs.
struct SurfaceFinishOptions {
  bool pair_triangles = false;  ///< remove_triangles (when the mesh has triangles)
  bool smooth = false;          ///< smooth_on_surface; without pair_triangles the elements
                                ///< are first repaired by repair_frozen_corners
  bool polish = false;          ///< polish_worst_elements
  double time_budget = 0.;      ///< seconds for all of them (0: none); each stage gets what
                                ///< the ones before it left
  double repair_sine = kRepairCornerSine;  ///< corners on three locked nodes repaired at or
                                           ///< below this sine (by the triangle-free finish,
                                           ///< or without it before the smoothing)
};

/// What finish_surface did: the reports of the stages it ran.
struct SurfaceFinishReport {
  TriangleRemovalReport removal;      ///< remove_triangles' or repair_frozen_corners' report;
                                      ///< only the triangle count when neither ran
  SurfaceSmoothingReport smoothing;   ///< when options.smooth
  PolishReport polish;                ///< when options.polish
  int first_new_node = 0;             ///< points from this index on were made by the finish
  bool out_of_time = false;           ///< the budget ran out in some stage
  std::string error;                  ///< not empty when nothing was done, and why
  double seconds = 0.;

  /// Whether the elements differ from the input's (the nodes may have moved either way).
  bool elements_changed() const;
};

/// Runs the stages on a surface's mesh in place: triangles paired into quads (or joined by
/// chords of new nodes), the nodes the finish made put onto the surface (from their guess
/// with surface.project, or over the whole surface with surface.closest, whichever lands
/// closer), removed nodes locked, then smoothing and the polish. No stage runs on a mesh
/// without elements, and a finish that fails (a mesh that is not a manifold that can be
/// oriented) leaves the mesh as it was with the error in the report.
/// @param[in,out] mesh  points, params, normals (the surface's, at the nodes), elements, locked
/// @param[in] surface   projection and normal
/// @param[in] options   which stages
/// @return the stages' reports
SurfaceFinishReport finish_surface(MixedMesh &mesh, const SurfaceGeometry &surface,
                                   const SurfaceFinishOptions &options);

/// What the finishes of a run did, summed over surfaces, as the log reports it.
struct FinishTotals {
  int surfaces = 0;         ///< finishes run
  int undone = 0;           ///< finishes whose result was not kept
  int out_of_time = 0;      ///< surfaces whose time budget ran out
  int triangles_before = 0;
  int merged_pairs = 0;     ///< of the kept finishes, from here on
  int chords = 0;
  int nodes_added = 0;
  int corners_repaired = 0;
  int nodes_removed = 0;
  int patches = 0;          ///< of every finish
  int patches_rejected = 0;
  int polished_nodes = 0;   ///< of the kept polishes
  double seconds = 0.;

  /// Counts a finish (kept or not) of the triangle-free finish and smoothing.
  void count_finish(const SurfaceFinishReport &report, bool kept);
  /// Counts a polish.
  void count_polish(const SurfaceFinishReport &report, bool kept);
  void add(const FinishTotals &other);
};

}  // namespace quadflow
