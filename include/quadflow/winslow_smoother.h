// include/quadflow/winslow_smoother.h: foldover-free Winslow smoothing of a planar mesh.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// Settings of winslow_smooth.
struct WinslowOptions {
  double lambda = 1. / 128.;  ///< weight of the area term g against the shape term f
  int max_outer = 30;         ///< epsilon updates at most (an untangling whose worst det J
                              ///< gains less than 1e-3 over 5 updates stops earlier)
  int max_inner = 200;        ///< LBFGS iterations per epsilon, at most
  double tolerance = 1e-4;    ///< stop once valid and the energy drops by less than this
                              ///< fraction in one outer iteration
  double time_budget = 0.;    ///< seconds (0: none), checked after each epsilon update: once
                              ///< spent, the points stop where they are if nothing folds
                              ///< there that did not fold before, else they go back
};

/// What winslow_smooth did.
struct WinslowReport {
  double min_det_before = 0.;  ///< smallest det J over the triangles, before
  double min_det_after = 0.;   ///< and after (> 0: nothing folds)
  double energy_before = 0.;   ///< f + lambda g at epsilon -> 0 (infinite when folded)
  double energy_after = 0.;
  int outer_iterations = 0;
  int lbfgs_iterations = 0;
  bool untangled = false;      ///< every triangle positive at the end
  bool out_of_time = false;    ///< the time budget ran out before the energy settled
};

/// Minimizes the regularized Winslow energy of Garanzha et al. 2021 ("Foldover-free maps in
/// 50 lines of code"), sum over triangles of f_eps(J) + lambda g_eps(J) with
/// f_eps = tr(J^T J) / chi(det J, eps), g_eps = (det J^2 + 1) / chi(det J, eps),
/// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, eps lowered as the paper does, with LBFGS
/// (LBFGS++) on analytic gradients. A quad enters as its four corner triangles (the double
/// cover, so that a valid result has convex quads), its ideal corner a right isosceles
/// triangle; a triangle's ideal shape is equilateral. The ideal size of an element is the
/// root mean square of its edge lengths on input, so that a graded mesh stays graded.
/// @param[in,out] points    #N planar node positions
/// @param[in] elements      #E elements: four node indices, or three and -1 (counter-clockwise)
/// @param[in] locked        #N flags: locked nodes do not move
/// @param[in] options       settings
/// @return what happened; points hold the result (unchanged if nothing could move)
WinslowReport winslow_smooth(std::vector<Eigen::Vector2d> &points,
                             const std::vector<std::array<int, 4>> &elements,
                             const std::vector<char> &locked,
                             const WinslowOptions &options = WinslowOptions());

}  // namespace quadflow
