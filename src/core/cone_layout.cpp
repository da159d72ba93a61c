// src/core/cone_layout.cpp: the sectors of a cone's lateral face.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/cone_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace quadflow {

namespace {

constexpr double kSectorAngle = 85. * M_PI / 180.;  // about a right angle per apex quad
constexpr int kFewestSectors = 2;
constexpr int kMostSectorsToStart = 6;
constexpr double kWidestSector = 0.53;  // of the whole angle

// k - 1 inner cuts at even positions nearest the angles i theta / k, each leaving room (two
// segments per sector) for the sectors after it.
std::vector<int> cuts_at_equal_angles(const std::vector<double> &psi, int k)
{
  const int n = (int)psi.size() - 1;
  const double theta = psi[n];
  std::vector<int> cut = {0};
  for(int i = 1; i < k; i++) {
    int best = cut.back() + 2;
    for(int j = best; j <= n - 2 * (k - i); j += 2)
      if(std::abs(psi[j] - theta * i / k) < std::abs(psi[best] - theta * i / k)) best = j;
    cut.push_back(best);
  }
  cut.push_back(n);
  return cut;
}

}  // namespace

std::vector<int> cone_cuts(const std::vector<double> &psi, double apex_angle, int seam_segments)
{
  const int n = (int)psi.size() - 1;
  const double theta = psi[n];
  const int k0 = std::max(kFewestSectors, (int)std::lround(apex_angle / kSectorAngle));
  for(int k = std::min(k0, kMostSectorsToStart); k <= n / 2; k++) {
    const std::vector<int> cut = cuts_at_equal_angles(psi, k);
    bool fits = true;
    for(int i = 0; i < k; i++)
      fits &= cut[i + 1] - cut[i] >= 2 && (cut[i + 1] - cut[i]) / 2 <= seam_segments - 1 &&
              psi[cut[i + 1]] - psi[cut[i]] <= kWidestSector * theta;
    if(fits) return cut;
  }
  return {};
}

}  // namespace quadflow
