// src/core/surface_finish.cpp: see include/quadflow/surface_finish.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/surface_finish.h"

#include <algorithm>

#include "quadflow/time_budget.h"

namespace quadflow {

namespace {

  // the nodes from first on, placed by the finish at the middle of what they split, onto
  // the surface: from their guess, or from anywhere if that lands closer (the guess may be
  // far off: the mean of parameters on either side of a seam)
  void place_new_nodes(MixedMesh &mesh, int first, const SurfaceGeometry &surface)
  {
    for(std::size_t i = first; i < mesh.points.size(); i++) {
      const Eigen::Vector3d p = mesh.points[i];
      Eigen::Vector3d closest, global;
      Eigen::Vector2d uv, global_uv;
      bool found = surface.project && surface.project(p, mesh.params[i], closest, uv);
      if(surface.closest && surface.closest(p, global, global_uv) &&
         (!found || (global - p).norm() < (closest - p).norm())) {
        closest = global;
        uv = global_uv;
        found = true;
      }
      if(!found) continue;
      mesh.points[i] = closest;
      mesh.params[i] = uv;
      if(i < mesh.normals.size()) mesh.normals[i] = surface.normal(uv);
    }
  }

  // the triangle-free finish, or the repairs alone before a smoothing; false on an error
  bool pair_or_repair(MixedMesh &mesh, const SurfaceFinishOptions &options,
                      SurfaceFinishReport &report)
  {
    TriangleRemovalReport &removal = report.removal;
    removal.triangles_before = removal.triangles_left = triangle_count(mesh);
    if(options.pair_triangles && removal.triangles_before > 0) {
      TriangleRemovalOptions pairing;
      pairing.time_budget = options.time_budget;
      pairing.repair_sine = options.repair_sine;
      removal = remove_triangles(mesh, pairing);
      report.out_of_time = removal.out_of_time;
    }
    else if(options.smooth) {
      // a polish alone keeps the elements as they are: it runs on a mesh that was finished
      // already, and the repairs there would make it another mesh
      removal = repair_frozen_corners(mesh, options.repair_sine);
    }
    if(!removal.error.empty()) report.error = removal.error;
    return removal.error.empty();
  }

}  // namespace

bool SurfaceFinishReport::elements_changed() const
{
  return removal.merged_pairs > 0 || removal.chords > 0 || removal.corners_repaired > 0 ||
         removal.reoriented > 0 || removal.pillows > 0 || !removal.nodes_removed.empty();
}

SurfaceFinishReport finish_surface(MixedMesh &mesh, const SurfaceGeometry &surface,
                                   const SurfaceFinishOptions &options)
{
  // each stage started with what the ones before it left
  const TimeBudget clock(options.time_budget);
  SurfaceFinishReport report;
  report.first_new_node = (int)mesh.points.size();
  if(mesh.elements.empty()) {
    report.error = "no element";
    return report;
  }
  if(!pair_or_repair(mesh, options, report)) return report;
  // removed nodes stay where they are; no element refers to them
  for(int i : report.removal.nodes_removed) mesh.locked[i] = 1;
  place_new_nodes(mesh, report.first_new_node, surface);
  if(options.smooth) {
    SurfaceSmoothingOptions smoothing;
    smoothing.time_budget = clock.left();
    report.smoothing = smooth_on_surface(mesh, surface, smoothing);
    report.out_of_time = report.out_of_time || report.smoothing.out_of_time;
  }
  if(options.polish) {
    PolishOptions polishing;
    polishing.time_budget = clock.left();
    report.polish = polish_worst_elements(mesh, surface, polishing);
    report.out_of_time = report.out_of_time || report.polish.out_of_time;
  }
  report.seconds = clock.elapsed();
  return report;
}

void FinishTotals::count_finish(const SurfaceFinishReport &report, bool kept)
{
  surfaces++;
  triangles_before += report.removal.triangles_before;
  patches += report.smoothing.patches;
  patches_rejected += report.smoothing.patches_rejected;
  seconds += report.seconds;
  if(!kept) {
    undone += report.error.empty();
    return;
  }
  merged_pairs += report.removal.merged_pairs;
  corners_repaired += report.removal.corners_repaired;
  nodes_removed += (int)report.removal.nodes_removed.size();
  chords += report.removal.chords;
  nodes_added += report.removal.nodes_added;
}

void FinishTotals::count_polish(const SurfaceFinishReport &report, bool kept)
{
  seconds += report.seconds;
  if(kept) polished_nodes += report.polish.nodes_moved;
}

void FinishTotals::add(const FinishTotals &o)
{
  surfaces += o.surfaces;
  undone += o.undone;
  out_of_time += o.out_of_time;
  triangles_before += o.triangles_before;
  merged_pairs += o.merged_pairs;
  chords += o.chords;
  nodes_added += o.nodes_added;
  corners_repaired += o.corners_repaired;
  nodes_removed += o.nodes_removed;
  patches += o.patches;
  patches_rejected += o.patches_rejected;
  polished_nodes += o.polished_nodes;
  seconds += o.seconds;
}

}  // namespace quadflow
