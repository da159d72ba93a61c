// include/quadflow/method_choice.h: which of a surface's candidate meshes quadflow keeps.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace quadflow {

/// Below this minSICN an element is degenerate: the sign of its SICN is rounding noise, and
/// the written mesh can read back inverted (a quad with two corners of Jacobian 1e-16 did).
constexpr double kDegenerateSICN = 1e-6;

/// A mesh made all-quad by chords of new nodes is kept without trying the next method only
/// from this minSICN up: the next method might need no chord.
constexpr double kChordQuality = 0.5;

/// A candidate mesh of one surface, as measured for the choice (Gmsh's minSICN per element).
struct CandidateQuality {
  int quads = 0;
  int triangles = 0;
  double min_sicn = 1.;  ///< smallest over the elements; 1 when there is none
  double sum_sicn = 0.;  ///< sum over the elements, for the mean

  int elements() const { return quads + triangles; }
};

/// The order between two meshes of one surface: valid (min SICN > 0) before invalid, then
/// fewer triangles, then a higher minimum SICN.
bool better(const CandidateQuality &a, const CandidateQuality &b);

/// The thresholds of a surface's choice.
struct ChoiceRules {
  double min_quality = kDegenerateSICN;  ///< a candidate must measure above this
                                         ///< (Mesh.QuadflowMinQuality, at least degenerate)
  double pattern_quality = 0.5;  ///< a pattern mesh is kept at once from this minSICN up
                                 ///< (Mesh.QuadflowPatternQuality)
  double chord_quality = kChordQuality;
  int triangle_floor = 0;        ///< triangles no mesh of the boundary avoids: 1 when its
                                 ///< segment count is odd
  bool all_quad = true;          ///< Mesh.QuadflowAllQuad: a mesh with triangles is held
                                 ///< while a later method may do without them
};

/// What becomes of a candidate.
enum class Verdict {
  keep,       ///< commit this candidate; no further method
  keep_held,  ///< commit the held candidate instead; no further method
  hold,       ///< this candidate replaces the held one; the next method is tried
  try_next,   ///< this candidate is dropped (a held one stays); the next method is tried
};

/// Which rule gave the verdict, for the log and the tests.
enum class ChoiceRule {
  good,           ///< valid, and nothing asks for another method
  held_better,    ///< the held candidate is better, or this one failed at the end
  last_method,    ///< failed, but no method is left: kept all the same
  triangles,      ///< valid with triangles beyond the floor, and all-quad is asked for
  chords,         ///< all-quad thanks to chords only, below chord_quality
  failed,         ///< the method failed, or its mesh is not valid
  pattern_weak,   ///< a valid pattern mesh below pattern_quality or with triangles
  pattern_untried,  ///< a valid pattern mesh of a layout that competes with the chain
};

/// A candidate made by a method of the fallback chain, after its finish.
struct ChainCandidate {
  CandidateQuality quality;
  std::string failure;        ///< why the method itself failed (empty: it made a mesh)
  bool meshed = false;        ///< Gmsh reported the surface meshed, whatever its quality: such
                              ///< a mesh is held as a last resort when it has elements
  bool needed_chords = false; ///< the finish joined triangles by chords of new nodes
  bool last = false;          ///< no method comes after this one
  bool past_deadline = false; ///< the surface's time budget is spent
};

/// The verdict on a candidate and why.
struct Choice {
  Verdict verdict = Verdict::try_next;
  ChoiceRule rule = ChoiceRule::failed;
  std::string reason;        ///< why the candidate is not good: its failure, or "left an
                             ///< element of SICN x (at most y)"; empty when it is
  bool out_of_time = false;  ///< the chain ends here because the time budget is spent
};

/// The verdict on a whole-face pattern mesh after its finish (nothing is held before it):
/// keep when valid, all-quad and at least rules.pattern_quality; hold when valid (a later
/// method may do better); try_next otherwise. An untried layout (compete: hex6, hept7, oct8,
/// or a pattern with some of the face's corners taken as flat) is never kept at once: held
/// when valid, it is kept only where the chain does no better.
Choice choose_pattern(const CandidateQuality &pattern, const ChoiceRules &rules,
                      bool compete = false);

/// The verdict on a candidate of the fallback chain, held the best candidate so far if any.
/// A failed or invalid candidate is dropped unless it is the last; with the time budget
/// spent, the chain ends at the first candidate that is good or when one is held. A valid
/// candidate with triangles (all-quad asked for) or needing chords below chord_quality is
/// held while a later method tries, unless the held one is better. At the end, the held
/// candidate wins when it is better, and always over a failed one.
Choice choose_method(const ChainCandidate &candidate,
                     const std::optional<CandidateQuality> &held, const ChoiceRules &rules);

/// Whether the finish's result replaces the mesh it started from: when it is valid and has
/// fewer triangles, or is no worse, or its input was not valid; otherwise only when it has
/// no more triangles and is no worse.
bool keep_finish(const CandidateQuality &before, const CandidateQuality &after,
                 double min_quality);

/// Whether the polish's result replaces its input: the same elements, no lower minimum.
bool keep_polish(const CandidateQuality &before, const CandidateQuality &after);

/// Whether a smoothing of a finished mesh (Gmsh's optimize "QuadflowWinslow") replaces it:
/// valid, as many triangles, no lower minimum.
bool keep_smoothing(const CandidateQuality &before, const CandidateQuality &after);

/// A topology pass (cavity remeshing) may lower a model's minimum SICN by this much at most:
/// the structure issue's bound on what the pass may cost.
constexpr double kTopologySICNLoss = 0.02;

/// Below this minimum SICN a surface's topology pass may not go unless the surface was lower
/// already, where the model's minimum is lower still (a mesh this good is fit for simulation;
/// Gmsh's own cavity remeshing, in its most conservative mode, takes a cavity from 0.3 up).
constexpr double kTopologyFairSICN = 0.4;

/// The least minimum SICN a topology pass may leave on a surface whose minimum is surface_min,
/// in a model whose minimum is model_min: kTopologySICNLoss below the smaller of surface_min and
/// max(model_min, kTopologyFairSICN). So the model's minimum falls by kTopologySICNLoss at most,
/// and a surface above kTopologyFairSICN stays above it.
double topology_floor(double surface_min, double model_min);

/// A quad mesh as the topology pass sees it: its quality and its interior irregular vertices
/// (quad_valence.h).
struct StructuredQuality {
  CandidateQuality quality;
  int irregular = 0;
};

/// Whether a topology pass's result may replace its input: fewer interior irregular vertices,
/// as many triangles, above min_quality and min_sicn_floor (topology_floor).
bool keep_topology(const StructuredQuality &before, const StructuredQuality &after,
                   double min_sicn_floor, double min_quality);

/// What one surface's topology change would do to the model.
struct TopologyChange {
  int irregular_removed = 0;  ///< interior irregular vertices fewer
  double sum_sicn_change = 0.;  ///< change of the sum of SICN over its elements
  int element_change = 0;     ///< change of its number of elements
};

/// Which changes to make so that the model's mean SICN (sum_sicn over elements, before any
/// change) falls by mean_loss at most (0: does not fall): every change that keeps the mean at
/// that least value or raises it, then those that lower it, most irregular vertices removed per
/// unit of mean lost first, while the changes made so far keep the mean at least there.
/// @return #C flags, 1 for the changes to make
std::vector<char> select_topology_changes(const std::vector<TopologyChange> &changes,
                                          double sum_sicn, int elements, double mean_loss = 0.);

/// A split into four (Mesh.QuadflowSubdivide) may leave a surface's minimum or mean SICN this
/// much below what a mesh made at the fine size would have at most: the bound the structure
/// issue puts on what structure may cost.
constexpr double kSplitSICNLoss = 0.02;

/// Why a surface's split and smoothed mesh is made again at the fine size from its split
/// curves, to compare.
enum class SplitRemesh {
  none,     ///< it is kept
  damaged,  ///< invalid, or a minimum SICN more than kSplitSICNLoss below the coarse mesh's
            ///< (new nodes on a curvature the coarse quads did not follow)
  poor,     ///< as good as the coarse mesh but below kTopologyFairSICN: a mesh at the fine
            ///< size may do better (a coarse quad across a narrow face keeps its shape split)
};

/// Why the split mesh is to be made again, judged against the coarse mesh it was split from.
SplitRemesh split_remesh_reason(const CandidateQuality &coarse, const CandidateQuality &split);

/// Whether a split surface keeps the smoothing that repaired only the frozen corners the split
/// did not make (lighter), not the one that repaired them all (repaired): each repair costs
/// interior irregular vertices (a quad split into five: four of valence 3 and one of 5), so
/// lighter must have fewer, be valid, have no more triangles, and not lower the model's
/// minimum SICN: at least model_floor (the lowest minimum the model's split surfaces are
/// expected to end with) or within kSplitSICNLoss of repaired's minimum. The caller judges the surface by
/// repaired's quality afterwards (split_remesh_reason): the corners it keeps are no reason to
/// mesh it again.
bool keep_lighter_repair(const StructuredQuality &repaired, const StructuredQuality &lighter,
                         double model_floor);

/// The poor split surfaces meshed again hold at most this share of the model's quads (the
/// worst one excepted). Cavity remeshing of a fine mesh costs more than its quads' share of the
/// coarse pass: A319 at 1.7% of the diagonal has 75% of its split quads on poor surfaces, and
/// meshing all of them again took 204 s against 28 s for the whole model (7a5c224).
constexpr double kPoorRemeshQuadShare = 0.1;

/// Which of the poor split surfaces (reason SplitRemesh::poor) to mesh again: the lowest
/// minimum SICN first (the model's minimum is the worst surface's), while the quads of those
/// taken stay within kPoorRemeshQuadShare of model_quads; the worst one is always taken.
/// @param[in] poor         #P split surfaces' qualities
/// @param[in] model_quads  the quads of the whole split model
/// @return #P flags, 1 for the surfaces to mesh again
std::vector<char> select_poor_remeshes(const std::vector<CandidateQuality> &poor,
                                       int model_quads);

/// A poor split surface's fine mesh with more than this many times the split mesh's elements
/// is not finished (cavity remeshing) nor compared: it is another resolution, and the cost of
/// the pass grows with it. The split doubles every curve's segments, also those whose count
/// the size does not set (a minimum count, the curvature), so a fine mesh of the split curves
/// can be much finer: A319 at 1.1% of the diagonal, surface 65, 3596 split quads, 14017 in the
/// fine mesh, whose cavity remeshing took 180 s of the model's 216 s (bfdcb56).
constexpr double kPoorRemeshElementRatio = 1.5;

/// Whether a surface's fine mesh of fine_elements, as its chain made it, is worth finishing
/// (cavity remeshing) and comparing (remesh_replaces_split): for a poor split, at most
/// kPoorRemeshElementRatio times the split's elements; for a damaged one, always.
bool remesh_comparable(int split_elements, double fine_elements, SplitRemesh reason);

/// Whether the fine mesh replaces the split one: valid, no more triangles, and the split one
/// invalid, or the fine one better by more than kSplitSICNLoss in minimum or mean SICN and not
/// worse by more than that in the other (in the mean, by more than half its minimum's gain when
/// that is larger); for a poor split, also with no more interior irregular vertices (its
/// structure is kept unless the split damaged the surface).
bool remesh_replaces_split(const StructuredQuality &split, const StructuredQuality &remesh,
                           SplitRemesh reason);

}  // namespace quadflow
