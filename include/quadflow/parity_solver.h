// include/quadflow/parity_solver.h: even boundaries for every surface (seed, Section 2).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace quadflow {

/// Which curves bound which surfaces, how many segments each curve has, and what changing a
/// curve by one segment costs.
struct ParityProblem {
  std::vector<std::vector<int>> surface_curves;  ///< #S lists of curve ids in [0, #C), with
                                                 ///< multiplicity: a seam listed twice cancels
  std::vector<int> segments;                     ///< #C segment counts n_j
  std::vector<double> flip_cost;                 ///< #C costs > 0 of n_j -> n_j +- 1;
                                                 ///< infinity: the curve is locked
};

/// A curve that may not change: user transfinite counts, extruded curves and the like.
constexpr double kLocked = std::numeric_limits<double>::infinity();

enum class ParityStatus {
  Solved,      ///< every surface has an even boundary after the flips
  Infeasible,  ///< some surfaces stay odd whatever is flipped (locked curves); see odd_surfaces
};

struct ParitySolution {
  ParityStatus status = ParityStatus::Solved;
  std::vector<int> flipped;       ///< curve ids, ascending; each n_j changes by one
  double cost = 0.;               ///< sum of flip_cost over flipped
  int odd_before = 0;             ///< surfaces with an odd boundary before the flips
  std::vector<int> odd_surfaces;  ///< surfaces still odd after the flips, ascending
  bool optimal = false;           ///< true when cost is proven minimal, given the surfaces
                                  ///< left odd by rule (left_odd_by_rule)
  /// Surfaces left odd because locked curves close their component with an odd total: one
  /// per such component, the one with the fewest free curves (a rule, not a minimum over the
  /// choices: another choice may cost less)
  int left_odd_by_rule = 0;
  double lower_bound = 0.;        ///< a proven lower bound of the minimal cost
};

struct ParityOptions {
  /// Null spaces up to this dimension are enumerated exactly (2^d candidates).
  int max_enumeration_dimension = 20;
  /// Components whose every free curve bounds at most two surfaces are solved exactly as a
  /// minimum-weight T-join; false forces the seed's elimination baseline everywhere.
  bool use_tjoin = true;
  /// The T-join's matching first pairs each odd surface with this many nearest odd surfaces;
  /// then the pairs whose dual constraint the matching's potentials break are added and it is
  /// solved again, until none is left (optimal) or after 12 rounds. A large value uses every
  /// pair (the full metric closure) at once.
  int nearest_terminals = 5;
  /// Seconds (0: none). Once spent, the matching's pricing rounds, the null space's
  /// enumeration and the greedy improvement stop where they are: every component still gets
  /// its flips (each round's matching, each combination, is a solution), optimal is false.
  double time_budget = 0.;
};

/// Minimum-cost set of curves whose change makes every surface's boundary segment count even:
/// min sum w_j x_j subject to A x = b over GF(2), A the surface-curve incidence mod 2 and
/// b_i the parity of surface i's boundary. The problem is split into connected components;
/// a component where every free curve bounds at most two surfaces is a T-join on the dual
/// graph (surfaces are nodes, curves are edges, a curve of one surface joins a free outside
/// node), solved exactly with shortest paths and a minimum-weight perfect matching. Other
/// components use Gaussian elimination over GF(2), exact enumeration of the null space when
/// its dimension is at most max_enumeration_dimension, and greedy improvement otherwise (then
/// optimal is false and lower_bound tells the gap).
/// @param[in] problem  ids in [0, #C), #segments == #flip_cost == #C, costs > 0 or kLocked
/// @return the flips; Infeasible (with the surfaces left odd) when locked curves leave a
///         component with an odd total
/// Throws std::invalid_argument on malformed input. No global state, no logging.
ParitySolution solve_parity(const ParityProblem &problem, const ParityOptions &options = {});

/// The seed's method alone, kept as a baseline: one Gaussian elimination over the whole
/// system, particular solution x(0) (free variables 0), then enumeration of the null space
/// when small, else greedy improvement with the null-space basis.
ParitySolution solve_parity_by_elimination(const ParityProblem &problem,
                                           int max_enumeration_dimension = 20);

/// Surfaces whose boundary is odd for the given flips (ascending).
std::vector<int> odd_surfaces(const ParityProblem &problem, const std::vector<int> &flipped);

}  // namespace quadflow
