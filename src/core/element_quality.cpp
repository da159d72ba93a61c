// src/core/element_quality.cpp: see include/quadflow/element_quality.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/element_quality.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace quadflow {

namespace {

  // sin(60°): an equilateral triangle's corners measure 1
  const double kTriangleCornerSine = std::sqrt(3.) / 2.;

  template <class CornerSine>
  double min_corner(const std::array<int, 4> &element, CornerSine sine)
  {
    const int n = element[3] < 0 ? 3 : 4;
    const double scale = n == 3 ? 1. / kTriangleCornerSine : 1.;
    double q = 1.;
    for(int k = 0; k < n; k++) {
      const int prev = element[(k + n - 1) % n], at = element[k], next = element[(k + 1) % n];
      q = std::min(q, std::min(1., sine(prev, at, next) * scale));
    }
    return q;
  }

}  // namespace

double scaled_jacobian(const std::vector<Eigen::Vector3d> &points,
                       const std::array<int, 4> &element, const Eigen::Vector3d &normal)
{
  return min_corner(element, [&](int prev, int at, int next) {
    const Eigen::Vector3d a = points[next] - points[at], b = points[prev] - points[at];
    const double den = a.norm() * b.norm();
    return den > 0. ? a.cross(b).dot(normal) / den : -1.;
  });
}

double scaled_jacobian(const std::vector<Eigen::Vector2d> &points,
                       const std::array<int, 4> &element)
{
  return min_corner(element, [&](int prev, int at, int next) {
    const Eigen::Vector2d a = points[next] - points[at], b = points[prev] - points[at];
    const double den = a.norm() * b.norm();
    return den > 0. ? (a.x() * b.y() - a.y() * b.x()) / den : -1.;
  });
}

double inverse_condition_number(const std::vector<Eigen::Vector3d> &points,
                                const std::array<int, 4> &element,
                                const Eigen::Vector3d &normal)
{
  if(element[3] < 0) {
    const Eigen::Vector3d &a = points[element[0]], &b = points[element[1]],
                          &c = points[element[2]];
    const double edges = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    if(!(edges > 0.)) return -1.;
    const double area = 0.5 * (b - a).cross(c - a).dot(normal);
    return std::max(-1., std::min(1., 4. * std::sqrt(3.) * area / edges));
  }
  double q = 1.;
  for(int k = 0; k < 4; k++) {
    const Eigen::Vector3d &at = points[element[k]];
    const Eigen::Vector3d a = points[element[(k + 1) % 4]] - at,
                          b = points[element[(k + 3) % 4]] - at;
    const double den = a.squaredNorm() + b.squaredNorm();
    if(!(den > 0.)) return -1.;
    q = std::min(q, 2. * a.cross(b).dot(normal) / den);
  }
  return std::max(-1., q);
}

Eigen::Vector3d polygon_normal(const std::vector<Eigen::Vector3d> &p,
                               const std::vector<int> &polygon)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const Eigen::Vector3d &o = p[polygon[0]];
  for(std::size_t k = 1; k + 1 < polygon.size(); k++)
    n += (p[polygon[k]] - o).cross(p[polygon[k + 1]] - o);
  const double len = n.norm();
  return len > 0. ? Eigen::Vector3d(n / len) : n;
}

}  // namespace quadflow
