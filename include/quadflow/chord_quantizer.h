// include/quadflow/chord_quantizer.h: chord subdivisions of a pattern for given side counts
// (seed, Section 3, equation 1), and the choice of a pattern for a face.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <vector>

#include "quadflow/pattern_catalogue.h"
#include "quadflow/time_budget.h"

namespace quadflow {

enum class ChordStatus {
  Solved,      ///< s holds strictly positive integers with sum_j w_ij s_j = N_i on every side
  NoSolution,  ///< no such integers exist (or the sides do not match the pattern's count)
};

struct ChordSolution {
  ChordStatus status = ChordStatus::NoSolution;
  std::vector<int> s;  ///< #c chord subdivisions s_j >= 1
  double score = 0.;   ///< sum_j (s_j - t_j)^2 / t_j, the deviation from the targets
  bool out_of_time = false;  ///< the time budget ran out before every candidate was tried: s
                             ///< is the best of those tried (a solution all the same)
};

/// Settings of quantize_chords.
struct ChordOptions {
  /// Free chords (those the side equations leave open) are enumerated exhaustively while
  /// the number of candidates stays below this; beyond, each free chord is searched in a
  /// window around its target.
  long max_candidates = 1000000;
  /// Seconds (0: none); once spent and a solution found, no further candidate is tried and the
  /// best one so far is the result (checked every kCandidatesPerCheck candidates; until a
  /// first solution, max_candidates alone bounds the search).
  double time_budget = 0.;
  static constexpr long kCandidatesPerCheck = 4096;
};

/// Among the strictly positive integer solutions of sum_j w_ij s_j = N_i (every side i), the
/// one closest to the targets t_j, in the sense of the score above. Chords crossing no side
/// get round(t_j), at least 1.
/// @param[in] w       #sides by #c integers w_ij >= 0
/// @param[in] N       #sides segment counts N_i
/// @param[in] target  #c targets t_j > 0
ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target,
                              const ChordOptions &options = ChordOptions());

/// The same within a budget already running (one budget for several solves).
ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target, const ChordOptions &options,
                              const TimeBudget &budget);

/// The targets t_j of a pattern's chords for a face whose sides have N_i segments: the
/// chord's drawn width times the face's mean number of segments per layout boundary edge.
std::vector<double> chord_targets(const Pattern &p, const std::vector<int> &N);

/// A pattern chosen for a face.
struct PatternMatch {
  int pattern = -1;    ///< index in the catalogue, -1: no pattern fits
  int rotation = 0;    ///< pattern side i lies on the face's side (i + rotation) mod m
  std::vector<int> s;  ///< chord subdivisions
  double score = 0.;   ///< as in ChordSolution
};

/// The pattern with m corners (m = N.size(), a face without corners passing its whole loop
/// as one side and m = 0) that has the fewest irregular vertices and, among those, the best
/// score, over every rotation of the face's sides.
/// @param[in] catalogue  completed patterns
/// @param[in] N          the face's sides: segment counts between successive convex corners,
///                       from its first corner; one entry for a face with 0 or 1 corner
/// @param[in] corners    the face's number of convex corners (0 or N.size())
/// @param[in] options    options.time_budget holds for the whole search: once spent, the best
///                       match found so far is the result (the search goes on until a first
///                       match, or the end)
PatternMatch match_pattern(const PatternCatalogue &catalogue, const std::vector<int> &N,
                           int corners, const ChordOptions &options = ChordOptions());

/// The sides of a loop of `total` segments between its corners (positions along the loop,
/// ascending): N_i from corner i to corner i + 1; one side, the whole loop, for 0 or 1 corner.
std::vector<int> sides_between(int total, const std::vector<int> &corners);

/// A pattern for a disk whose convex corners no pattern solves, some of them taken as flat
/// boundary nodes (two quads there instead of one, the corner's angle split between them).
struct FlattenedMatch {
  PatternMatch match;      ///< on sides_between(total, the corners kept); pattern -1: none
  std::vector<int> kept;   ///< the corners kept, indices into the face's corners, ascending
};

/// Settings of match_pattern_flattening.
struct FlattenOptions {
  ChordOptions chords;           ///< its time budget holds for the whole search
  int most_flattened = 2;        ///< corners taken as flat at most: a disk with more than
                                 ///< max_corners + most_flattened gets none
  double most_turn = 1.75;       ///< radians: a corner turning more (an interior angle below
                                 ///< about 80 degrees) stays a corner
  int max_corners = 8;           ///< the most corners the catalogue's layouts have
};

/// The fewest corners flattened (each subset of that size, of corners turning at most
/// options.most_turn), then the pattern with the fewest irregular vertices, then the smallest
/// summed turn of the corners flattened, then the best score.
/// @param[in] total    the loop's segments
/// @param[in] corners  positions of the face's convex corners along the loop, ascending
/// @param[in] turn     each corner's turn in radians (to the inside of the loop)
FlattenedMatch match_pattern_flattening(const PatternCatalogue &catalogue, int total,
                                        const std::vector<int> &corners,
                                        const std::vector<double> &turn,
                                        const FlattenOptions &options = FlattenOptions());

}  // namespace quadflow
