// Tests of include/quadflow/thin_band.h: when two sides make a thin band, and the counts that
// make them face each other.
#include <catch2/catch.hpp>

#include <cmath>

#include "quadflow/thin_band.h"

using quadflow::BandSide;

namespace {

// n nodes evenly round a circle of radius r in the plane z = 0, each segment's first
BandSide circle(int n, double r, double target)
{
  BandSide s;
  for(int k = 0; k < n; k++) {
    const double t = 2. * M_PI * k / n;
    s.nodes.push_back({r * std::cos(t), r * std::sin(t), 0.});
  }
  s.length = n * 2. * r * std::sin(M_PI / n);
  s.target = target;
  return s;
}

}  // namespace

TEST_CASE("measure_thin_band: counts close, one segment wide", "[thin_band]")
{
  // radii 10 and 10.8, 64 segments of about 1: width 0.8 < 1.5 segments
  const quadflow::ThinBand band = quadflow::measure_thin_band(circle(64, 10., 64.),
                                                              circle(64, 10.8, 64.));
  CHECK(band.thin);
  CHECK(band.count == 64);
  CHECK(band.width == Approx(0.8).epsilon(1e-3));
  CHECK(band.segment == Approx(2. * M_PI * 10.4 / 64.).epsilon(1e-3));
  // two segments wide: not thin
  CHECK_FALSE(quadflow::measure_thin_band(circle(64, 10., 64.), circle(64, 12., 64.)).thin);
  // counts apart by more than 20% of their mean (64 and 80: 16 > 0.2 x 72): not thin,
  // however narrow; 64 and 78 (14 < 0.2 x 71) are
  CHECK_FALSE(quadflow::measure_thin_band(circle(64, 10., 64.), circle(80, 10.1, 80.)).thin);
  CHECK(quadflow::measure_thin_band(circle(64, 10., 64.), circle(78, 10.1, 78.)).thin);
  // an empty side
  CHECK_FALSE(quadflow::measure_thin_band(BandSide(), circle(64, 10., 64.)).thin);
}

TEST_CASE("measure_thin_band: the common count nearest both targets", "[thin_band]")
{
  // 60 and 63: 61 or 62, whichever the targets are nearer
  CHECK(quadflow::measure_thin_band(circle(60, 10., 60.), circle(63, 10.3, 60.)).count == 61);
  CHECK(quadflow::measure_thin_band(circle(60, 10., 66.), circle(63, 10.3, 66.)).count == 62);
  // an even sum: its half
  CHECK(quadflow::measure_thin_band(circle(60, 10., 90.), circle(62, 10.3, 90.)).count == 61);
}

TEST_CASE("mean_nearest_distance: from each point to the nearest of the others", "[thin_band]")
{
  const std::vector<Eigen::Vector3d> a = {{0., 0., 0.}, {1., 0., 0.}};
  const std::vector<Eigen::Vector3d> b = {{0., 1., 0.}, {1., 3., 0.}, {5., 0., 0.}};
  CHECK(quadflow::mean_nearest_distance(a, b) == Approx((1. + std::sqrt(2.)) / 2.));
  CHECK(quadflow::mean_nearest_distance({}, b) == 0.);
}

TEST_CASE("spread_segment_change: longest curves first, one segment each in turn",
          "[thin_band]")
{
  using Made = std::vector<std::pair<int, int>>;
  const std::vector<double> lengths = {1., 3., 2.};
  const std::vector<int> counts = {4, 10, 6}, minimum = {1, 1, 1};
  // +2: the longest (1) and the next (2)
  CHECK(quadflow::spread_segment_change(lengths, counts, minimum, 22) ==
        Made{{1, 11}, {2, 7}, {0, 4}});
  // +4: one each, then the longest again
  CHECK(quadflow::spread_segment_change(lengths, counts, minimum, 24) ==
        Made{{1, 12}, {2, 7}, {0, 5}});
  // -1, and no change
  CHECK(quadflow::spread_segment_change(lengths, counts, minimum, 19) ==
        Made{{1, 9}, {2, 6}, {0, 4}});
  CHECK(quadflow::spread_segment_change(lengths, counts, minimum, 20) ==
        Made{{1, 10}, {2, 6}, {0, 4}});
  // the minima: a curve at its least count is passed over; all at theirs, nothing
  CHECK(quadflow::spread_segment_change(lengths, counts, {1, 10, 1}, 19) ==
        Made{{1, 10}, {2, 5}, {0, 4}});
  CHECK(quadflow::spread_segment_change(lengths, counts, {4, 10, 6}, 19).empty());
  // equal lengths keep their order
  CHECK(quadflow::spread_segment_change({2., 2.}, {3, 3}, {1, 1}, 7) == Made{{0, 4}, {1, 3}});
}

TEST_CASE("facing_segment_counts: the first side's segments between the nodes facing each "
          "curve's ends", "[thin_band]")
{
  using Counts = std::vector<int>;
  // 24 nodes; curves starting at the nodes nearest 0, 11 and 17
  CHECK(quadflow::facing_segment_counts(24, {0, 11, 17}, 1, {1, 1, 1}) == Counts{11, 6, 7});
  // the second side the other way round
  CHECK(quadflow::facing_segment_counts(24, {0, 17, 11}, -1, {1, 1, 1}) == Counts{7, 6, 11});
  // below a curve's minimum, two curve ends at one node, a single curve: none
  CHECK(quadflow::facing_segment_counts(24, {0, 11, 17}, 1, {1, 7, 1}).empty());
  CHECK(quadflow::facing_segment_counts(24, {0, 11, 11}, 1, {1, 1, 1}).empty());
  CHECK(quadflow::facing_segment_counts(24, {3}, 1, {1}).empty());
  // counts that go round twice do not add up to the loop
  CHECK(quadflow::facing_segment_counts(24, {0, 16, 8}, 1, {1, 1, 1}).empty());
}
