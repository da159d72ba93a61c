// src/core/thin_band.cpp: see include/quadflow/thin_band.h
#include "quadflow/thin_band.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace quadflow {

double mean_nearest_distance(const std::vector<Eigen::Vector3d> &a,
                             const std::vector<Eigen::Vector3d> &b)
{
  double sum = 0.;
  for(const Eigen::Vector3d &u : a) {
    double d = std::numeric_limits<double>::max();
    for(const Eigen::Vector3d &v : b) d = std::min(d, (u - v).norm());
    sum += d;
  }
  return a.empty() ? 0. : sum / (double)a.size();
}

namespace {

  // The count between the two sides' that deviates least, relatively, from both targets
  int common_count(int n0, int n1, double target0, double target1)
  {
    const auto deviation = [&](int n) {
      return std::abs(n - target0) / target0 + std::abs(n - target1) / target1;
    };
    int n = (n0 + n1) / 2;
    if((n0 + n1) % 2 && deviation(n + 1) < deviation(n)) n++;
    return n;
  }

}  // namespace

ThinBand measure_thin_band(const BandSide &a, const BandSide &b)
{
  ThinBand band;
  const int n0 = (int)a.nodes.size(), n1 = (int)b.nodes.size();
  if(!n0 || !n1) return band;
  if(std::abs(n0 - n1) > std::max(2., kBandCountSpread * 0.5 * (n0 + n1))) return band;
  band.segment = (a.length + b.length) / (n0 + n1);
  band.width = std::max(mean_nearest_distance(a.nodes, b.nodes),
                        mean_nearest_distance(b.nodes, a.nodes));
  if(!(band.width < kBandWidthSegments * band.segment)) return band;
  band.thin = true;
  band.count = common_count(n0, n1, a.target, b.target);
  return band;
}

std::vector<std::pair<int, int>> spread_segment_change(const std::vector<double> &lengths,
                                                       const std::vector<int> &counts,
                                                       const std::vector<int> &minimum,
                                                       int total)
{
  std::vector<int> order(lengths.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return lengths[x] > lengths[y]; });
  std::vector<int> c;
  for(int i : order) c.push_back(counts[i]);
  int delta = total - std::accumulate(counts.begin(), counts.end(), 0);
  // each pass moves every curve by one segment at most: the change fits in this many
  for(int pass = 0; delta && pass < 2 * total + 2; pass++)
    for(std::size_t k = 0; k < order.size() && delta; k++) {
      const int step = delta > 0 ? 1 : -1;
      if(c[k] + step < std::max(1, minimum[order[k]])) continue;
      c[k] += step;
      delta -= step;
    }
  if(delta != 0) return {};
  std::vector<std::pair<int, int>> made;
  for(std::size_t k = 0; k < order.size(); k++) made.push_back({order[k], c[k]});
  return made;
}

std::vector<int> facing_segment_counts(int M, const std::vector<int> &at, int dir,
                                       const std::vector<int> &minimum)
{
  const int K = (int)at.size();
  if(K <= 1 || M <= 0) return {};
  std::vector<int> counts;
  int total = 0;
  for(int i = 0; i < K; i++) {
    const int m = (((at[(i + 1) % K] - at[i]) * dir) % M + M) % M;
    if(m < std::max(1, minimum[i])) return {};
    counts.push_back(m);
    total += m;
  }
  if(total != M) return {};
  return counts;
}

}  // namespace quadflow
