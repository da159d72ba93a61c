// include/quadflow/surface_smoother.h: Winslow smoothing of a mesh on a curved surface, by
// near-planar patches.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <functional>

#include "quadflow/mixed_mesh.h"
#include "quadflow/winslow_smoother.h"

namespace quadflow {

/// The surface a mesh lies on, seen through two functions. They must not keep state: the
/// smoother may call them from several threads for different surfaces.
struct SurfaceGeometry {
  /// The point of the surface closest to p, searched from the parameters guess; writes its
  /// parameters into uv. Returns false when there is none (the node then stays).
  std::function<bool(const Eigen::Vector3d &p, const Eigen::Vector2d &guess,
                     Eigen::Vector3d &closest, Eigen::Vector2d &uv)>
    project;
  /// The unit normal at parameters uv, on the side the mesh must face.
  std::function<Eigen::Vector3d(const Eigen::Vector2d &uv)> normal;
  /// The point of the surface closest to p, searched over the whole surface without a guess
  /// (may be empty): for nodes a stage makes, whose guess can be far off.
  std::function<bool(const Eigen::Vector3d &p, Eigen::Vector3d &closest, Eigen::Vector2d &uv)>
    closest;
};

/// The surface's unit normal at every node of mesh (from its params), all turned to the side
/// the elements face: the side their summed Newell normals point to.
std::vector<Eigen::Vector3d> facing_normals(const MixedMesh &mesh, const SurfaceGeometry &surface);

/// The unit mean of the normals at an element's nodes (zero if they cancel).
Eigen::Vector3d element_normal(const std::array<int, 4> &element,
                               const std::vector<Eigen::Vector3d> &normals);

/// Settings of smooth_on_surface.
struct SurfaceSmoothingOptions {
  double max_normal_angle = 25.;  ///< degrees: a patch grows while its nodes' normals stay
                                  ///< within this angle of its first node's normal (the
                                  ///< first node's ring joins if within 90 degrees)
  int max_patch_nodes = 4000;     ///< a patch stops growing at this many nodes
  int max_sweeps = 4;             ///< passes over the whole mesh, at most
  double stable = 1e-2;           ///< a sweep that moves no node by more than this fraction
                                  ///< of the mean edge length ends the smoothing
  double time_budget = 0.;        ///< seconds (0: none): once spent, no further patch is
                                  ///< started and the nodes keep the last accepted positions
  WinslowOptions winslow;         ///< settings of each patch's planar smoothing
};

/// What smooth_on_surface did.
struct SurfaceSmoothingReport {
  double min_quality_before = 0.;  ///< smallest scaled_jacobian over the elements
  double min_quality_after = 0.;
  double mean_quality_before = 0.;
  double mean_quality_after = 0.;
  int sweeps = 0;
  int patches = 0;           ///< patches smoothed
  int patches_rejected = 0;  ///< patch results undone because they made the patch worse
  int nodes_moved = 0;       ///< distinct nodes that moved
  bool out_of_time = false;  ///< the time budget ran out before the nodes stopped moving
};

/// The pragmatic scheme of section 5.2 of the seed method: from a node not yet visited, grow
/// a patch breadth-first over the elements while its nodes stay near-coplanar, project it onto
/// its mean plane, smooth it there with winslow_smooth (its border and locked nodes fixed),
/// put the nodes back onto the surface (closest point, searched from each node's own
/// parameters so that a node stays on its side of a seam or a pole), and keep the result only
/// if the patch's smallest scaled Jacobian did not decrease. Sweeps over the mesh until the
/// nodes stop moving. Elements are measured against the surface normal at their nodes.
/// @param[in,out] mesh  points, params (one per node), elements, locked
/// @param[in] surface   projection and normal
/// @param[in] options   settings
/// @return qualities before and after; mesh.points and mesh.params hold the result
SurfaceSmoothingReport smooth_on_surface(MixedMesh &mesh, const SurfaceGeometry &surface,
                                         const SurfaceSmoothingOptions &options =
                                           SurfaceSmoothingOptions());

}  // namespace quadflow
