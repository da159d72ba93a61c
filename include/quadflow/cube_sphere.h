// include/quadflow/cube_sphere.h: a whole sphere as the six faces of a cube projected on it
// (equal angles along each cube edge, as in the "equiangular cubed sphere" of Ronchi et al.
// 1996), with a seam along grid lines for a CAD sphere's meridian.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace quadflow {

/// The grid of a cubed sphere of radius 1 about the origin.
struct CubeSphere {
  /// every grid point once, a unit vector, in the order of its position in the frame (x, y, z),
  /// rounded to 1e-9 and compared lexicographically
  std::vector<Eigen::Vector3d> direction;
  /// 6 n^2 quads, each cube face's cells row by row, counter-clockwise seen from outside
  std::vector<std::array<int, 4>> quads;
  /// the points on the half plane of the frame's x and z (y = 0, x >= 0), from the south pole
  /// (-z) to the north pole (+z): 2 n + 1 of them, n on the side face and n / 2 on each
  /// polar face
  std::vector<int> seam;
};

/// The cubed sphere in a frame: its poles at -z and +z (the centres of two cube faces), the
/// seam through x (the centre of a third).
/// @param[in] frame  x, y, z: orthonormal, right-handed
/// @param[in] n      cells along each cube edge, even and >= 2
CubeSphere cube_sphere(const std::array<Eigen::Vector3d, 3> &frame, int n);

}  // namespace quadflow
