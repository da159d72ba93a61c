// Tests of include/quadflow/surface_shape.h: corners, the kinds of surfaces, a tube's circles
// and the prediction of a pattern.
#include <catch2/catch.hpp>

#include <cmath>

#include "quadflow/surface_shape.h"

using quadflow::classify_surface;
using quadflow::LoopCorners;
using quadflow::LoopCurves;
using quadflow::SurfaceKind;

namespace {

constexpr double kDeg = M_PI / 180.;
constexpr int kPole = -1;  // a degenerate curve's id in the loops below (the curve 100)

// a loop of curve ids; kPole stands for a degenerate curve (id 100, 101, ... in order)
LoopCurves loop(const std::vector<int> &ids)
{
  LoopCurves l;
  int pole = 100;
  for(int id : ids) {
    l.curve.push_back(id == kPole ? pole++ : id);
    l.degenerate.push_back(id == kPole);
  }
  return l;
}

SurfaceKind kind_of(const std::vector<LoopCurves> &loops)
{
  return classify_surface(loops).kind;
}

}  // namespace

TEST_CASE("corner_kind: a turn past 45 degrees either way is a corner, at a pole past 150 a tip",
          "[surface_shape]")
{
  CHECK(quadflow::corner_kind(44. * kDeg) == 0);
  CHECK(quadflow::corner_kind(-44. * kDeg) == 0);
  CHECK(quadflow::corner_kind(46. * kDeg) == 1);
  CHECK(quadflow::corner_kind(-46. * kDeg) == -1);
  CHECK(quadflow::corner_kind(90. * kDeg) == 1);
  // at a pole the sign of a tip's turn is lost: convex either way
  CHECK(quadflow::corner_kind(-160. * kDeg, true) == 1);
  CHECK(quadflow::corner_kind(-160. * kDeg, false) == -1);
  CHECK(quadflow::corner_kind(-100. * kDeg, true) == -1);
  CHECK(quadflow::corner_kind(30. * kDeg, true) == 0);
}

TEST_CASE("classify_surface: disks, rings and what is neither", "[surface_shape]")
{
  CHECK(kind_of({loop({1, 2, 3, 4})}) == SurfaceKind::disk);
  CHECK(kind_of({loop({1})}) == SurfaceKind::disk);  // a disk bounded by one circle
  const quadflow::SurfaceShape dome = classify_surface({loop({1, kPole})});
  CHECK(dome.kind == SurfaceKind::disk);
  CHECK(dome.poles == 1);
  CHECK(kind_of({loop({1, 2, 3, 4}), loop({5})}) == SurfaceKind::ring);
  // a hole in a tube's face, a hole and a pole, three loops, a curve three times
  const quadflow::SurfaceShape pipe = classify_surface({loop({1, 2, 3, 2}), loop({5})});
  CHECK(pipe.kind == SurfaceKind::other);
  CHECK(pipe.seams == 1);
  CHECK(pipe.poles == 0);
  CHECK(pipe.holed_wall);
  CHECK_FALSE(classify_surface({loop({1, 2, 3, 4}), loop({5})}).holed_wall);
  CHECK_FALSE(classify_surface({loop({1, kPole}), loop({5})}).holed_wall);
  CHECK_FALSE(classify_surface({loop({1, 2, 3, 2})}).holed_wall);  // a tube
  CHECK(kind_of({loop({1, kPole}), loop({5})}) == SurfaceKind::other);
  CHECK(kind_of({loop({1}), loop({2}), loop({3})}) == SurfaceKind::other);
  CHECK(kind_of({loop({1, 2, 1, 3, 1})}) == SurfaceKind::other);
  CHECK(kind_of({}) == SurfaceKind::other);
  CHECK(kind_of({loop({})}) == SurfaceKind::other);
}

TEST_CASE("classify_surface: tubes and tori as four chains from the first seam occurrence",
          "[surface_shape]")
{
  // a cylinder's face: circle 1, seam 2, circle 3, seam 2 back
  const quadflow::SurfaceShape tube = classify_surface({loop({1, 2, 3, 2})});
  REQUIRE(tube.kind == SurfaceKind::tube);
  CHECK(tube.chains == std::vector<std::vector<int>>({{1}, {2}, {3}, {0}}));
  CHECK(tube.seam_chains == std::vector<int>({0, 2}));
  CHECK(tube.seams == 1);
  // circles of several curves are chains of several positions
  const quadflow::SurfaceShape split = classify_surface({loop({1, 4, 2, 3, 5, 2})});
  REQUIRE(split.kind == SurfaceKind::tube);
  CHECK(split.chains == std::vector<std::vector<int>>({{2}, {3, 4}, {5}, {0, 1}}));
  const quadflow::SurfaceShape torus = classify_surface({loop({1, 2, 1, 2})});
  REQUIRE(torus.kind == SurfaceKind::torus);
  CHECK(torus.seam_chains == std::vector<int>({0, 1, 2, 3}));
  CHECK(torus.seams == 2);
  // seams that do not face each other, a seam walked back at once, two seams in a row
  CHECK(kind_of({loop({1, 1, 2, 2})}) == SurfaceKind::other);
  CHECK(kind_of({loop({1, 2, 2, 3})}) == SurfaceKind::other);
  CHECK(kind_of({loop({1, 2, 3, 2, 4, 3})}) == SurfaceKind::other);
}

TEST_CASE("classify_surface: cones and spheres by their poles and seam", "[surface_shape]")
{
  // a cone: the rim, the seam, the apex, the seam back; the rim of one curve or several
  CHECK(kind_of({loop({1, 2, kPole, 2})}) == SurfaceKind::cone);
  CHECK(kind_of({loop({kPole, 2, 1, 3, 2})}) == SurfaceKind::cone);
  // a seam that does not reach the apex, a rim curve twice, two apexes
  CHECK(kind_of({loop({kPole, 1, 2, 3, 2})}) == SurfaceKind::other);
  CHECK(kind_of({loop({kPole, 2, 1, 2, 3})}) == SurfaceKind::other);
  CHECK(kind_of({loop({kPole, 2, 1, 3, 1, 2})}) == SurfaceKind::other);
  CHECK(kind_of({loop({1, kPole, 2, 3, kPole, 2})}) == SurfaceKind::other);
  // a sphere: a meridian twice and its poles, or a meridian twice alone
  const quadflow::SurfaceShape sphere = classify_surface({loop({1, kPole, 1, kPole})});
  CHECK(sphere.kind == SurfaceKind::sphere);
  CHECK(sphere.poles == 2);
  CHECK(kind_of({loop({1, 1})}) == SurfaceKind::sphere);
  CHECK(kind_of({loop({1, kPole, 1})}) == SurfaceKind::sphere);
}

TEST_CASE("tube_circles: a tube's two single-curve circles, ascending, nothing else",
          "[surface_shape]")
{
  using P = std::pair<int, int>;
  CHECK(quadflow::tube_circles(classify_surface({loop({1, 2, 3, 2})})) == P(0, 2));
  CHECK(quadflow::tube_circles(classify_surface({loop({2, 1, 2, 3})})) == P(1, 3));
  CHECK(quadflow::tube_circles(classify_surface({loop({1, 4, 2, 3, 2})})) == P(-1, -1));
  CHECK(quadflow::tube_circles(classify_surface({loop({1, 2, 1, 2})})) == P(-1, -1));
  // a cone whose rim is one curve is four curves with a seam too, but has no second circle
  CHECK(quadflow::tube_circles(classify_surface({loop({1, 2, kPole, 2})})) == P(-1, -1));
  CHECK(quadflow::tube_circles(classify_surface({loop({1, 2, 3, 4})})) == P(-1, -1));
}

TEST_CASE("likely_pattern: what the pattern meshers will most likely take", "[surface_shape]")
{
  const quadflow::SurfaceShape disk = classify_surface({loop({1, 2, 3, 4})});
  CHECK(quadflow::likely_pattern(disk, {LoopCorners{4, 0, 1.}}, false));
  CHECK(quadflow::likely_pattern(disk, {LoopCorners{5, 0, 1.}}, false));
  // hex6, hept7 and oct8 rarely solve a CAD face's sides: not predicted
  CHECK_FALSE(quadflow::likely_pattern(disk, {LoopCorners{6, 0, 1.}}, false));
  CHECK_FALSE(quadflow::likely_pattern(disk, {LoopCorners{4, 1, 1.}}, false));
  CHECK_FALSE(quadflow::likely_pattern(disk, {}, false));  // corners not measured

  const quadflow::SurfaceShape ring = classify_surface({loop({1, 2, 3, 4}), loop({5})});
  const LoopCorners square{4, 0, 4.}, circle{0, 0, 1.};
  CHECK(quadflow::likely_pattern(ring, {square, circle}, false));
  // the larger loop is the outer one, whichever comes first
  CHECK(quadflow::likely_pattern(ring, {circle, square}, false));
  CHECK(quadflow::likely_pattern(ring, {LoopCorners{0, 0, 0.5}, LoopCorners{3, 0, 9.}},
                                 false));
  // a square hole in a round face
  CHECK_FALSE(quadflow::likely_pattern(ring, {LoopCorners{0, 0, 9.}, square}, false));
  CHECK_FALSE(quadflow::likely_pattern(ring, {LoopCorners{5, 1, 4.}, circle}, false));
  CHECK(quadflow::prediction_reads_corners(ring));
  CHECK(quadflow::prediction_reads_corners(disk));
  // a tube's wall with a hole: predicted as a ring, to be left out of the guiding field
  const quadflow::SurfaceShape wall = classify_surface({loop({1, 2, 3, 2}), loop({5})});
  CHECK(quadflow::prediction_reads_corners(wall));
  CHECK(quadflow::likely_pattern(wall, {square, circle}, false));
  CHECK_FALSE(quadflow::likely_pattern(wall, {square, LoopCorners{4, 0, 1.}}, false));
  CHECK_FALSE(quadflow::prediction_reads_corners(classify_surface({loop({1, 2, 3, 2})})));
  CHECK_FALSE(quadflow::prediction_reads_corners(
    classify_surface({loop({1}), loop({2}), loop({3})})));

  CHECK(quadflow::likely_pattern(classify_surface({loop({1, 2, 3, 2})}), {}, false));
  CHECK(quadflow::likely_pattern(classify_surface({loop({1, 2, 1, 2})}), {}, false));
  CHECK_FALSE(quadflow::likely_pattern(classify_surface({loop({1, 4, 2, 3, 2})}), {}, false));
  CHECK(quadflow::likely_pattern(classify_surface({loop({1, 2, kPole, 2})}), {}, false));
  const quadflow::SurfaceShape sphere = classify_surface({loop({1, kPole, 1, kPole})});
  CHECK(quadflow::likely_pattern(sphere, {}, true));
  CHECK_FALSE(quadflow::likely_pattern(sphere, {}, false));
  CHECK_FALSE(quadflow::likely_pattern(classify_surface({loop({1}), loop({2}), loop({3})}),
                                       {}, false));
}
