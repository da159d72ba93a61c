// include/quadflow/thin_band.h: an annulus or a short tube one element wide, measured from its
// two sides' curve meshes, and the segment counts that make its sides face each other.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// One side of a candidate band: an annulus's loop, or a tube's circle.
struct BandSide {
  std::vector<Eigen::Vector3d> nodes;  ///< its curves' nodes, each segment's first
  double length = 0.;                  ///< the length of its segments, summed
  double target = 0.;                  ///< the segments the size field asks for, summed
};

/// Two sides are a thin band when their counts are within kBandCountSpread of their mean (or
/// 2 segments) ...
constexpr double kBandCountSpread = 0.2;
/// ... and the band is narrower than this many mean segments: one layer of quads across (the
/// ring pattern's count of segments across rounds to 1).
constexpr double kBandWidthSegments = 1.5;

/// What measure_thin_band finds.
struct ThinBand {
  bool thin = false;
  int count = 0;        ///< the common count: between the two sides' counts, the one that
                        ///< deviates least from the targets
  double width = 0.;    ///< the larger mean distance from one side's nodes to the other's
  double segment = 0.;  ///< the mean segment length over both sides
};

/// Whether two sides make a thin band, and the count both are to get.
ThinBand measure_thin_band(const BandSide &a, const BandSide &b);

/// The mean over a's points of the distance to the nearest of b's (0 when a is empty).
double mean_nearest_distance(const std::vector<Eigen::Vector3d> &a,
                             const std::vector<Eigen::Vector3d> &b);

/// One side's curves made to total segments: the change spread over the longest curves first
/// (ties in the given order), one segment each in turn, never below a curve's minimum.
/// @param[in] lengths  #C curve lengths
/// @param[in] counts   #C segment counts now
/// @param[in] minimum  #C least segment counts
/// @param[in] total    the side's count to reach
/// @return (curve, count) for every curve, longest first; empty when the minima forbid it
std::vector<std::pair<int, int>> spread_segment_change(const std::vector<double> &lengths,
                                                       const std::vector<int> &counts,
                                                       const std::vector<int> &minimum,
                                                       int total);

/// The counts of an annulus's second side that face the first side's nodes: each of its K
/// curves gets as many segments as the first side (M nodes round its loop) has between the
/// nodes nearest that curve's two ends, walked the way dir says (facing arcs of 11 and 12
/// segments had drifted a whole segment apart, folding the quads between them).
/// @param[in] M        the first side's nodes
/// @param[in] at       #K the first side's node nearest each curve's start, in loop order
/// @param[in] dir      +1 or -1, the way the second side runs against the first
/// @param[in] minimum  #K least segment counts
/// @return #K counts, or empty when one would fall below its minimum, the counts do not add
///         up to M, or K is 1
std::vector<int> facing_segment_counts(int M, const std::vector<int> &at, int dir,
                                       const std::vector<int> &minimum);

}  // namespace quadflow
