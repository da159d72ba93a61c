// include/quadflow/element_quality.h: a signed shape measure of triangles and quads in space.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// Smallest scaled Jacobian over the corners of an element, signed against a normal.
/// At each corner, the sine of the angle between its two edges, times the sign of their
/// cross product along @p normal; a triangle's corners are divided by sin(60°), so that
/// an equilateral triangle and a square both measure 1. A flat, reflex or inverted corner
/// gives 0 or less; a degenerate edge gives -1.
/// @param[in] points  node positions
/// @param[in] element four node indices, or three and -1 for a triangle
/// @param[in] normal  the surface's unit normal at the element (the side it must face)
/// @return a value in [-1, 1]
double scaled_jacobian(const std::vector<Eigen::Vector3d> &points,
                       const std::array<int, 4> &element, const Eigen::Vector3d &normal);

/// The same measure for a planar element, counter-clockwise meaning valid.
double scaled_jacobian(const std::vector<Eigen::Vector2d> &points,
                       const std::array<int, 4> &element);

/// Gmsh's minSICN of a straight-sided element: the smallest inverse condition number of its
/// Jacobian, signed against a normal. Unlike scaled_jacobian it also falls with stretching.
/// A quad corner with edges a and b measures 2 (a x b).normal / (|a|^2 + |b|^2), a 4 x 1
/// rectangle 8/17; a triangle measures 4 sqrt(3) (signed area) / (sum of its squared edges).
/// A square and an equilateral triangle measure 1; a flat, inverted or degenerate element 0 or
/// less.
/// @param[in] points  node positions
/// @param[in] element four node indices, or three and -1 for a triangle
/// @param[in] normal  the surface's unit normal at the element (the side it must face)
/// @return a value in [-1, 1]
double inverse_condition_number(const std::vector<Eigen::Vector3d> &points,
                                const std::array<int, 4> &element,
                                const Eigen::Vector3d &normal);

/// The unit normal of a polygon in space (the sum of the cross products of its fan from its
/// first node, normalized; zero when they cancel).
/// @param[in] points   node positions
/// @param[in] polygon  node indices in order, at least 3
Eigen::Vector3d polygon_normal(const std::vector<Eigen::Vector3d> &points,
                               const std::vector<int> &polygon);

}  // namespace quadflow
