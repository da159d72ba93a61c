// src/core/cube_sphere.cpp: the cubed sphere's grid.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/cube_sphere.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace quadflow {

namespace {

// A point's key: its cube position in the frame, rounded, so that the points the cube's faces
// share are found once.
using GridKey = std::array<long long, 3>;
constexpr double kKeyScale = 1e9;

Eigen::Vector3d unit(const Eigen::Vector3d &v)
{
  const double n = v.norm();
  return n > 0. ? Eigen::Vector3d(v * (1. / n)) : v;
}

// The six cube faces, each by its axis and two tangents, right-handed.
std::array<std::array<Eigen::Vector3d, 3>, 6> cube_faces(const std::array<Eigen::Vector3d, 3> &f)
{
  const Eigen::Vector3d &x = f[0], &y = f[1], &z = f[2];
  return {{{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}}};
}

}  // namespace

CubeSphere cube_sphere(const std::array<Eigen::Vector3d, 3> &frame, int n)
{
  if(n < 2 || n % 2) throw std::invalid_argument("cube_sphere: n odd or below 2");
  const Eigen::Vector3d &x = frame[0], &y = frame[1], &z = frame[2];
  const auto faces = cube_faces(frame);
  std::map<GridKey, Eigen::Vector3d> position;
  std::vector<std::vector<GridKey>> keys(6);
  std::vector<std::pair<double, GridKey>> on_seam;
  for(int f = 0; f < 6; f++)
    for(int j = 0; j <= n; j++)
      for(int i = 0; i <= n; i++) {
        const double alpha = -M_PI / 4 + i * (M_PI / 2) / n;
        const double beta = -M_PI / 4 + j * (M_PI / 2) / n;
        const Eigen::Vector3d q =
          faces[f][0] + faces[f][1] * std::tan(alpha) + faces[f][2] * std::tan(beta);
        const GridKey key = {std::llround(q.dot(x) * kKeyScale),
                             std::llround(q.dot(y) * kKeyScale),
                             std::llround(q.dot(z) * kKeyScale)};
        keys[f].push_back(key);
        if(!position.emplace(key, unit(q)).second) continue;
        if(key[1] == 0 && key[0] >= 0) on_seam.emplace_back(unit(q).dot(z), key);
      }
  std::sort(on_seam.begin(), on_seam.end());
  CubeSphere s;
  std::map<GridKey, int> index;
  for(const auto &[key, d] : position) {
    index[key] = (int)s.direction.size();
    s.direction.push_back(d);
  }
  for(int f = 0; f < 6; f++)
    for(int j = 0; j < n; j++)
      for(int i = 0; i < n; i++) {
        const std::vector<GridKey> &k = keys[f];
        s.quads.push_back({index[k[j * (n + 1) + i]], index[k[j * (n + 1) + i + 1]],
                           index[k[(j + 1) * (n + 1) + i + 1]], index[k[(j + 1) * (n + 1) + i]]});
      }
  for(const auto &p : on_seam) s.seam.push_back(index[p.second]);
  return s;
}

}  // namespace quadflow
