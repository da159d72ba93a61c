// include/quadflow/surface_shape.h: what kind of surface a CAD face is for the patterns (a
// disk, a ring, a tube, a torus, a cone, a sphere), from its boundary loops, and what counts as
// a corner of a loop: one classification for the prediction, the pattern meshers and the
// parity pass.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace quadflow {

/// A turn of more than this many degrees either way, where a loop's curves meet, is a corner
/// (+ convex, - reflex); less is a smooth joint (a circle cut into arcs).
constexpr double kCornerTurnDegrees = 45.;
/// At a pole the turn's sign is lost; a turn of more than this either way is a convex tip.
constexpr double kPoleTipDegrees = 150.;

/// +1 a convex corner, -1 a reflex one, 0 a smooth joint.
/// @param[in] turn  the signed turn in radians, positive to the left of the loop (towards its
///                  inside) about the surface normal
/// @param[in] pole  at a degenerate curve or where the surface normal vanishes
int corner_kind(double turn, bool pole = false);

/// One boundary loop: its curves in order. A curve is a seam when it is twice in one loop (the
/// two sides of a periodic surface's cut), a pole when it is degenerate (a point of the loop).
struct LoopCurves {
  std::vector<int> curve;        ///< curve ids, in the loop's order
  std::vector<char> degenerate;  ///< #curve: the curve is a point
};

enum class SurfaceKind {
  disk,    ///< one loop, no curve twice (poles allowed)
  ring,    ///< two loops, no curve twice, no pole
  tube,    ///< one loop of four chains: a circle, a seam, the other circle, the seam back
  torus,   ///< one loop of four seam occurrences: two seams, each twice
  cone,    ///< one loop: the apex (one pole), the seam, a rim of curves once each, the seam
  sphere,  ///< one loop whose only curve that is not a pole is a seam (a round sphere, if
           ///< its geometry says so too)
  other,   ///< anything else
};

/// A surface's kind and the parts of its loop that the meshers of that kind read.
struct SurfaceShape {
  SurfaceKind kind = SurfaceKind::other;
  std::string why;  ///< other: why no kind fits
  /// tube, torus: four chains of loop positions from the first seam occurrence on, each seam
  /// occurrence alone and the curves between them together
  std::vector<std::vector<int>> chains;
  std::vector<int> seam_chains;  ///< tube, torus: which chains are seam occurrences
  int poles = 0;                 ///< degenerate curves in the loops (also for other)
  int seams = 0;                 ///< curves twice in a loop (also for other, on two loops)
  /// other: two loops, a seam and no pole, a tube's wall with a hole in it. No pattern takes
  /// it, yet the prediction takes it for a ring (likely_pattern), so that it is left out of the
  /// guiding field: with it in, 15_cylinder_head.brep, the one model of scripts/same_meshes.py's
  /// 82 that has such faces, came out worse at both sizes (mean SICN 0.410 -> 0.393 at Gmsh's
  /// default size, 0.641 -> 0.633 at 2%; interior irregular vertices 1250 -> 1268 and 2023 ->
  /// 2331).
  bool holed_wall = false;
};

/// The kind of a surface from its loops alone.
/// @param[in] loops  its boundary loops, curve ids shared between loops where curves are
SurfaceShape classify_surface(const std::vector<LoopCurves> &loops);

/// A tube whose circles are single curves (its loop A, S, B, S back, or S, A, S back, B): the
/// positions of A and B in the loop, ascending, or {-1, -1} for any other surface. The parity
/// pass ties these circles (each is one curve's mesh) and measures such a tube as a thin band.
/// @param[in] shape  from classify_surface
std::pair<int, int> tube_circles(const SurfaceShape &shape);

/// The most convex corners of a disk that patterns/ has a layout for (oct8); a disk with more
/// gets a pattern only with some of its corners taken as flat (match_pattern_flattening).
/// likely_pattern predicts one for at most 5.
constexpr int kMostDiskCorners = 8;

/// The most convex corners of the seed's layouts (pent5). A larger layout (hex6, hept7, oct8)
/// competes with the fallback chain instead of being kept at once, and likely_pattern predicts
/// a pattern for at most this many corners.
constexpr int kMostSeedDiskCorners = 5;

/// The corners of one loop, counted.
struct LoopCorners {
  int convex = 0;
  int reflex = 0;
  double area = 0.;  ///< |signed area| in the parameter plane
};

/// Whether likely_pattern reads the corners of the surface's loops: a disk's, a ring's, a holed
/// wall's.
bool prediction_reads_corners(const SurfaceShape &shape);

/// Whether a surface will most likely take a whole-face pattern, from its shape and its loops'
/// corners (before its boundary has a mesh, so without side counts): a disk with at most 5
/// convex corners and no reflex one; a tube or a torus whose chains are single curves; a cone;
/// a round sphere; a ring (or a holed wall, as if it were one) whose outer loop (the larger)
/// has no reflex corner and whose hole has no corner.
/// @param[in] shape    from classify_surface
/// @param[in] corners  one per loop, measured (where prediction_reads_corners; others may pass
///                     none)
/// @param[in] round    a sphere's geometry is a round sphere
bool likely_pattern(const SurfaceShape &shape, const std::vector<LoopCorners> &corners,
                    bool round);

}  // namespace quadflow
