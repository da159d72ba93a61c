// include/quadflow/mesh_statistics.h: what a run of quadflow produced, surface by surface.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace quadflow {

/// The mesh of one surface, as the adapter measured it after meshing.
struct SurfaceMeshReport {
  int tag = -1;            ///< the surface's tag in the model
  std::string method;      ///< the method that made the kept mesh ("PoP + Blossom", ...)
  int quads = 0;           ///< number of quadrangles
  int triangles = 0;       ///< number of triangles
  double min_sicn = 0.;    ///< minimum SICN over the elements (1 when there is none)
  double sum_sicn = 0.;    ///< sum of SICN over the elements, for the mean
  int attempts = 1;        ///< methods tried, the kept one included
  double seconds = 0.;     ///< wall time spent on this surface, all attempts included
  std::string triangles_kept;  ///< why the kept mesh has triangles where quads only were
                               ///< asked for (empty when it has none or the caller did not say)
  int irregular_made = 0;      ///< interior irregular vertices of the kept mesh as its method
                               ///< made it (interior_valences), before the triangle-free finish
  int irregular_finished = 0;  ///< ... after the finish (the chords add some, merges remove)
};

/// Totals over the surfaces of one run.
struct MeshSummary {
  int surfaces = 0;                      ///< number of reports
  std::map<std::string, int> by_method;  ///< surfaces per method name
  int quads = 0;                         ///< sum of quads
  int triangles = 0;                     ///< sum of triangles
  int fallbacks = 0;                     ///< surfaces that needed more than one method
  double min_sicn = 1.;                  ///< minimum SICN over all elements (1 when none)
  double mean_sicn = 0.;                 ///< mean SICN over all elements (0 when none)
  double seconds = 0.;                   ///< sum of the surfaces' wall times
  int irregular_made = 0;                ///< sum of SurfaceMeshReport::irregular_made
  int irregular_finished = 0;            ///< sum of SurfaceMeshReport::irregular_finished

  /// Fraction of quads among all elements, 0 when there is none.
  double quad_fraction() const;
};

/// Adds up per-surface reports.
/// @param[in] reports  #S reports, in any order
/// @return their totals; an empty input gives an empty summary
MeshSummary summarize_meshes(const std::vector<SurfaceMeshReport> &reports);

/// The summary's counts as one line of text, e.g.
/// "3 surfaces (2 PoP + Blossom, 1 Frontal + Blossom), 1200 quads, 0 triangles".
std::string describe_counts(const MeshSummary &summary);

/// The surfaces that keep triangles for a reason of the user's, grouped by that reason, as one
/// line of text: "62, 66 (extruded); 1 (discrete, no parametrization)". A surface counts when
/// it has triangles and reason_of(its report) is not empty (its reason); groups in the order of
/// their first surface's tag, tags ascending. Empty when no surface counts.
struct KeptTriangles {
  int surfaces = 0;  ///< surfaces counted
  std::string text;  ///< the grouped line
};
KeptTriangles describe_kept_triangles(
    const std::vector<SurfaceMeshReport> &reports,
    const std::function<std::string(const SurfaceMeshReport &report)> &reason_of);

/// Tags as ascending ranges of consecutive tags, e.g. {9, 1, 2, 3, 6, 10} -> "1-3, 6, 9-10";
/// a tag given twice counts once; empty for none.
std::string describe_tag_ranges(std::vector<int> tags);

}  // namespace quadflow
