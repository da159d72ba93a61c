// include/quadflow/parity_groups.h: which curves of a model flip together in the parity pass,
// and what a flip costs (seed, Section 2).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <vector>

#include "quadflow/parity_solver.h"

namespace quadflow {

/// What the parity pass knows of each curve of a model, before curves are grouped into the
/// solver's variables. Curve ids are indices in [0, #C).
struct ParityCurves {
  std::vector<std::vector<int>> surface_curves;  ///< #S lists of curve ids, with multiplicity
  std::vector<int> segments;  ///< #C segment counts
  std::vector<int> master;    ///< #C the curve whose mesh this one copies (a periodic
                              ///< master), or -1; a copy always flips with its master
  std::vector<int> follows;   ///< #C the curve this one is tied to (a tube's other circle, a
                              ///< thin band's other side), or -1; dropped when no solution is
                              ///< found with it
  std::vector<char> locked;   ///< #C may not change (for a copy: may not be made anew from its
                              ///< master); a group with a locked curve does not flip
  std::vector<char> held;     ///< #C stays as it is unless no solution is found so (a thin
                              ///< band's side, given as many segments as the other)
};

/// The solver's variables: one per group of curves that flip together.
struct ParityGroups {
  std::vector<std::vector<int>> surface_variables;  ///< #S lists of variable ids
  std::vector<int> root;                 ///< #V the curve standing for each variable
  std::vector<std::vector<int>> copies;  ///< #V the periodic copies on the surfaces of the
                                         ///< root and of the curves tied to it
  std::vector<std::vector<int>> tied;    ///< #V the curves tied to the root on the surfaces
  std::vector<char> locked;              ///< #V the group may not flip
  bool softened = false;                 ///< ties and held curves were left out
};

/// Groups the curves: each curve of a surface stands for its master's group, a master for
/// the curve it follows (transitively). Variables are numbered in the order their roots first
/// appear on the surfaces; copies and tied curves are listed in ascending id, each once.
/// @param[in] curves      ids in range; master and follows without cycles
/// @param[in] with_ties   false: follows and held are left out (the fallback when the problem
///                        has no solution with them)
/// Throws std::invalid_argument on malformed input.
ParityGroups group_parity_curves(const ParityCurves &curves, bool with_ties);

/// How a flip is priced.
enum class FlipPricing {
  deviation,   ///< the added relative deviation from the size field's target, times the
               ///< group's size (the minimum-cost method)
  seed,        ///< the seed's weight 1 / n_j, flips still placed by the deviation
  split_only,  ///< one more segment by a split that keeps every node (the repair during 2D):
               ///< groups of one curve only, plus 1 per surface along it meshed already
};

/// What a variable's flip does and costs.
struct FlipPrice {
  double cost = kLocked;  ///< the solver's weight
  double deviation = 0.;  ///< the added relative deviation from the target (the report's cost)
  int segments = 0;       ///< the root's segment count after the flip
};

/// The price of flipping the group of variable v from n = segments of its root to n + 1 or,
/// when that deviates less from the target and stays at least max(1, minimum), n - 1.
/// @param[in] groups   from group_parity_curves
/// @param[in] v        a variable
/// @param[in] n        the root's segment count
/// @param[in] target   the root's real-valued target count (> 0)
/// @param[in] minimum  Gmsh's least segment count for the root
/// @param[in] meshed   split_only: the surfaces along the root meshed already, each costing 1
///                     (its mesh is made again)
/// A locked group, or under split_only a group of more than one curve, stays at n (kLocked).
FlipPrice price_flip(const ParityGroups &groups, int v, int n, double target, int minimum,
                     FlipPricing pricing, int meshed = 0);

/// Whether price_flip reads its target for variable v: when the group may flip (the caller
/// then looks the target up in the size field, which costs).
bool flip_needs_target(const ParityGroups &groups, int v, FlipPricing pricing);

/// The solver's problem over the groups: each variable with its root's segment count and its
/// price's cost.
/// @param[in] prices  #V
ParityProblem grouped_problem(const ParityGroups &groups, const ParityCurves &curves,
                              const std::vector<FlipPrice> &prices);

}  // namespace quadflow
