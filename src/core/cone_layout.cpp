// src/core/cone_layout.cpp: the sectors of a cone's lateral face.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/cone_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "quadflow/chord_quantizer.h"

namespace quadflow {

namespace {

constexpr double kSectorAngle = 85. * M_PI / 180.;  // about a right angle per apex quad
constexpr int kFewestSectors = 2;
constexpr int kMostSectorsToStart = 6;
constexpr double kWidestSector = 0.5;  // of the whole angle: past it the apex quad folds
// a sector of exactly half (an even rim cut in two) passes, whatever the rounding of its angles
constexpr double kAngleRounding = 1e-9;  // of the whole angle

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

// The products in the order Gmsh's SVector3 takes them, so that the positions stay those the
// adapter computed before this moved here (scripts/same_meshes.py compares meshes byte for byte).
double dot3(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}

Eigen::Vector3d cross3(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  return Eigen::Vector3d(a.y() * b.z() - b.y() * a.z(), -(a.x() * b.z() - b.x() * a.z()),
                         a.x() * b.y() - b.x() * a.y());
}

double length3(const Eigen::Vector3d &a) { return std::sqrt(dot3(a, a)); }

double angle_between(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
  return std::atan2(length3(cross3(a, b)), dot3(a, b));
}

double signed_area(const std::vector<Eigen::Vector2d> &p)
{
  double a = 0.;
  for(std::size_t k = 0; k < p.size(); k++) {
    const Eigen::Vector2d &u = p[k], &v = p[(k + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a / 2.;
}

Eigen::Vector2d polar_to_plane(const Eigen::Vector2d &polar)
{
  return Eigen::Vector2d(polar[0] * std::cos(polar[1]), polar[0] * std::sin(polar[1]));
}

// The sector's boundary in the developed plane, in ConeSector's order
std::vector<Eigen::Vector2d> sector_boundary(const ConeDevelopment &cone,
                                             const std::vector<int> &cut, int i, bool reversed,
                                             const std::vector<std::vector<Eigen::Vector2d>> &line)
{
  const int R = (int)line[i].size() - 1;
  std::vector<Eigen::Vector2d> at;
  for(int m = R; m > 0; m--) at.push_back(polar_to_plane(line[i][m]));
  for(int j = cut[i]; j < cut[i + 1]; j++)
    at.push_back(polar_to_plane(Eigen::Vector2d(cone.rho[j], cone.psi[j])));
  for(int m = 0; m < R; m++) at.push_back(polar_to_plane(line[i + 1][m]));
  if(reversed) std::reverse(at.begin() + 1, at.end());
  return at;
}

}  // namespace

std::string develop_cone_rim(const Eigen::Vector3d &apex, const std::vector<Eigen::Vector3d> &rim,
                             ConeDevelopment &cone)
{
  const int n = (int)rim.size() - 1;
  cone.psi.assign(n + 1, 0.);
  cone.rho.resize(n + 1);
  for(int j = 0; j <= n; j++) {
    cone.rho[j] = length3(rim[j] - apex);
    if(!(cone.rho[j] > 0.)) return "a rim node at the apex";
    if(j) cone.psi[j] = cone.psi[j - 1] + angle_between(rim[j - 1] - apex, rim[j] - apex);
  }
  if(!(cone.psi[n] > 0.)) return "a flat apex";
  return "";
}

Eigen::Vector2d cone_uv(const ConeDevelopment &cone, double r, double angle)
{
  const std::vector<double> &psi = cone.psi, &rho = cone.rho;
  const int n = (int)psi.size() - 1, q = 1 - cone.periodic;
  int j = (int)(std::upper_bound(psi.begin(), psi.end(), angle) - psi.begin());
  j = std::max(1, std::min(n, j));
  const double w = psi[j] > psi[j - 1] ? (angle - psi[j - 1]) / (psi[j] - psi[j - 1]) : 0.;
  const Eigen::Vector2d uv_rim = cone.rim_uv[j - 1] + (cone.rim_uv[j] - cone.rim_uv[j - 1]) * w;
  const double rho_there = rho[j - 1] + (rho[j] - rho[j - 1]) * w;
  Eigen::Vector2d uv = uv_rim;
  uv[q] = cone.apex_q + (uv_rim[q] - cone.apex_q) * std::max(0., std::min(1., r / rho_there));
  return uv;
}

bool cone_sectors_reversed(const ConeDevelopment &cone,
                           const std::vector<Eigen::Vector2d> &seam_uv)
{
  const int p = cone.periodic, q = 1 - p, n = (int)cone.rim_uv.size() - 1;
  const int R = (int)seam_uv.size() - 1;
  const double start = cone.rim_uv[0][p], end = cone.rim_uv[n][p];
  // the cut-open face: the apex, down the seam at the rim's start, the rim, up the seam at its end
  std::vector<Eigen::Vector2d> open;
  Eigen::Vector2d uv;
  uv[p] = 0.5 * (start + end);
  uv[q] = cone.apex_q;
  open.push_back(uv);
  for(int m = R - 1; m > 0; m--) {
    uv = seam_uv[m];
    uv[p] = start;
    open.push_back(uv);
  }
  for(int j = 0; j <= n; j++) open.push_back(cone.rim_uv[j]);
  for(int m = 1; m < R; m++) {
    uv = seam_uv[m];
    uv[p] = end;
    open.push_back(uv);
  }
  return signed_area(open) < 0.;
}

ConeSector cone_sector(const Pattern &tri3, const ConeDevelopment &cone,
                       const std::vector<int> &cut, int i, bool reversed,
                       const std::vector<std::vector<Eigen::Vector2d>> &developed)
{
  ConeSector sector;
  const int R = (int)developed[i].size() - 1;
  const std::vector<int> sides = {R, cut[i + 1] - cut[i], R};
  const ChordSolution chords = quantize_chords(tri3.w, sides, chord_targets(tri3, sides));
  if(chords.status != ChordStatus::Solved) {
    sector.why = "a sector no tri3 takes";
    return sector;
  }
  sector.mesh = pattern_mesh(tri3, chords.s);
  const std::vector<Eigen::Vector2d> at = sector_boundary(cone, cut, i, reversed, developed);
  if(sector.mesh.boundary_nodes != (int)at.size()) {
    sector.why = "a sector's boundary does not match (a bug)";
    return sector;
  }
  const std::vector<Eigen::Vector2d> x = harmonic_positions(sector.mesh, at);
  // angles run from 0 to the whole angle, beyond pi too: each one taken nearest the sector's
  const double middle = 0.5 * (cone.psi[cut[i]] + cone.psi[cut[i + 1]]);
  for(int v = sector.mesh.boundary_nodes; v < sector.mesh.node_count; v++) {
    const double r = x[v].norm(), angle = std::atan2(x[v].y(), x[v].x());
    sector.uv.push_back(
        cone_uv(cone, r, angle + 2 * M_PI * std::round((middle - angle) / (2 * M_PI))));
  }
  return sector;
}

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
              psi[cut[i + 1]] - psi[cut[i]] <= (kWidestSector + kAngleRounding) * theta;
    if(fits) return cut;
  }
  return {};
}

}  // namespace quadflow
