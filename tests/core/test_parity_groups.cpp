// Tests of include/quadflow/parity_groups.h: curves that flip together, and the price of a flip.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "quadflow/parity_groups.h"

using namespace quadflow;

namespace {

  // n curves, each on its own, free
  ParityCurves free_curves(int n, std::vector<std::vector<int>> surfaces)
  {
    ParityCurves c;
    c.surface_curves = std::move(surfaces);
    c.segments.assign(n, 4);
    c.master.assign(n, -1);
    c.follows.assign(n, -1);
    c.locked.assign(n, 0);
    c.held.assign(n, 0);
    return c;
  }

}  // namespace

TEST_CASE("group_parity_curves: a periodic copy stands for its master's variable",
          "[parity_groups]")
{
  // curve 1 is the periodic copy of curve 0; surfaces {0, 2} and {1, 3}
  ParityCurves c = free_curves(4, {{0, 2}, {1, 3}});
  c.master[1] = 0;
  const ParityGroups g = group_parity_curves(c, true);
  REQUIRE(g.root == std::vector<int>{0, 2, 3});
  CHECK(g.surface_variables == std::vector<std::vector<int>>{{0, 1}, {0, 2}});
  CHECK(g.copies[0] == std::vector<int>{1});
  CHECK(g.tied[0].empty());
  CHECK(g.locked == std::vector<char>{0, 0, 0});
  // a copy that may not be made anew from its master locks the group
  c.locked[1] = 1;
  CHECK(group_parity_curves(c, true).locked[0]);
}

TEST_CASE("group_parity_curves: tied curves flip together unless the ties are dropped",
          "[parity_groups]")
{
  // a tube: surface 0 bounded by circles 0 and 1 (and seam 2, twice); caps 1 and 2
  ParityCurves c = free_curves(3, {{0, 2, 1, 2}, {0}, {1}});
  c.follows[1] = 0;
  const ParityGroups tied = group_parity_curves(c, true);
  REQUIRE(tied.root == std::vector<int>{0, 2});
  CHECK(tied.tied[0] == std::vector<int>{1});
  CHECK(tied.surface_variables[2] == std::vector<int>{0});
  CHECK_FALSE(tied.softened);
  const ParityGroups apart = group_parity_curves(c, false);
  CHECK(apart.root == std::vector<int>{0, 2, 1});
  CHECK(apart.tied[0].empty());
  CHECK(apart.softened);
  // a chain of ties ends at its first curve
  ParityCurves chain = free_curves(3, {{2}, {1}, {0}});
  chain.follows[2] = 1;
  chain.follows[1] = 0;
  const ParityGroups g = group_parity_curves(chain, true);
  CHECK(g.root == std::vector<int>{0});
  CHECK(g.tied[0] == std::vector<int>{1, 2});
}

TEST_CASE("group_parity_curves: the copies of a tied curve are the group's copies",
          "[parity_groups]")
{
  // a tube (circles 0 and 1, 1 tied to 0) and its periodic copy (circles 2 and 3, copies of 0
  // and 1): one variable, both copies made anew when it flips
  ParityCurves c = free_curves(4, {{0, 1}, {2, 3}});
  c.follows[1] = 0;
  c.master[2] = 0;
  c.master[3] = 1;
  const ParityGroups g = group_parity_curves(c, true);
  REQUIRE(g.root == std::vector<int>{0});
  CHECK(g.surface_variables == std::vector<std::vector<int>>{{0, 0}, {0, 0}});
  CHECK(g.tied[0] == std::vector<int>{1});
  CHECK(g.copies[0] == std::vector<int>{2, 3});
  // without the ties: two variables, each with its own copy
  const ParityGroups apart = group_parity_curves(c, false);
  REQUIRE(apart.root == std::vector<int>{0, 1});
  CHECK(apart.copies[0] == std::vector<int>{2});
  CHECK(apart.copies[1] == std::vector<int>{3});
}

TEST_CASE("group_parity_curves: held curves stay unless the ties are dropped",
          "[parity_groups]")
{
  ParityCurves c = free_curves(3, {{0, 1}, {1, 2}});
  c.held[1] = 1;
  CHECK(group_parity_curves(c, true).locked == std::vector<char>{0, 1, 0});
  CHECK(group_parity_curves(c, false).locked == std::vector<char>{0, 0, 0});
  // a held curve tied to a free one holds the group too
  c.follows[1] = 0;
  CHECK(group_parity_curves(c, true).locked == std::vector<char>{1, 0});
}

TEST_CASE("group_parity_curves: malformed input is refused", "[parity_groups]")
{
  ParityCurves c = free_curves(2, {{0, 5}});
  CHECK_THROWS_AS(group_parity_curves(c, true), std::invalid_argument);
  c = free_curves(2, {{0, 1}});
  c.follows[0] = 1;
  c.follows[1] = 0;
  CHECK_THROWS_AS(group_parity_curves(c, true), std::invalid_argument);
  CHECK_NOTHROW(group_parity_curves(c, false));
  c = free_curves(2, {{0}});
  c.locked.pop_back();
  CHECK_THROWS_AS(group_parity_curves(c, true), std::invalid_argument);
}

TEST_CASE("price_flip: the added deviation from the target, for every curve of the group",
          "[parity_groups]")
{
  ParityCurves c = free_curves(3, {{0, 1}, {2}});
  c.master[1] = 0;
  const ParityGroups g = group_parity_curves(c, true);
  // 4 segments for a target of 4.6: one more gets closer, at the least cost, twice (a copy)
  const FlipPrice up = price_flip(g, 0, 4, 4.6, 1, FlipPricing::deviation);
  CHECK(up.segments == 5);
  CHECK(up.cost == Approx(2e-6));
  CHECK(up.deviation == up.cost);
  // 4 segments for 3.2: one fewer, (0.8 - 0.8) / 3.2 -> the least cost
  const FlipPrice down = price_flip(g, 1, 4, 3.2, 1, FlipPricing::deviation);
  CHECK(down.segments == 3);
  CHECK(down.cost == Approx(1e-6));
  // 4 for 2.5: one fewer adds the least deviation, (1.5 - 1.5) / 2.5, but not below Gmsh's
  // minimum of 4 segments: one more, (2.5 - 1.5) / 2.5
  const FlipPrice floor = price_flip(g, 1, 4, 2.5, 4, FlipPricing::deviation);
  CHECK(floor.segments == 5);
  CHECK(floor.cost == Approx(0.4));
  // the seed's weight: 1 / n, the deviation still reported
  const FlipPrice seed = price_flip(g, 1, 4, 2.5, 4, FlipPricing::seed);
  CHECK(seed.cost == Approx(0.25));
  CHECK(seed.deviation == Approx(0.4));
}

TEST_CASE("price_flip: a split alone, for a curve without copies or ties, costing the surfaces "
          "it un-meshes",
          "[parity_groups]")
{
  ParityCurves c = free_curves(3, {{0, 1}, {2}});
  c.master[1] = 0;
  const ParityGroups g = group_parity_curves(c, true);
  CHECK(price_flip(g, 0, 4, 4.6, 1, FlipPricing::split_only).cost == kLocked);
  const FlipPrice split = price_flip(g, 1, 4, 4.5, 1, FlipPricing::split_only, 2);
  CHECK(split.segments == 5);
  CHECK(split.deviation == Approx(1e-6 / 4.5));
  CHECK(split.cost == Approx(2. + 1e-6 / 4.5));
  c.locked[2] = 1;
  const FlipPrice locked =
    price_flip(group_parity_curves(c, true), 1, 4, 4.5, 1, FlipPricing::deviation);
  CHECK(locked.cost == kLocked);
  CHECK(locked.segments == 4);
}

TEST_CASE("grouped_problem: a tube's circles flip as one variable", "[parity_groups]")
{
  // the tube (circles 0 and 1, seam 2) and two caps with 5 segments each: the caps are odd,
  // the tube even; flipping the tied circles together fixes both caps at once
  ParityCurves c = free_curves(3, {{0, 2, 1, 2}, {0}, {1}});
  c.segments = {5, 5, 3};
  c.follows[1] = 0;
  const ParityGroups g = group_parity_curves(c, true);
  std::vector<FlipPrice> prices;
  for(std::size_t v = 0; v < g.root.size(); v++)
    prices.push_back(price_flip(g, (int)v, c.segments[g.root[v]], 5.2, 1,
                                FlipPricing::deviation));
  const ParitySolution s = solve_parity(grouped_problem(g, c, prices));
  CHECK(s.status == ParityStatus::Solved);
  CHECK(s.flipped == std::vector<int>{0});
  CHECK(prices[0].segments == 6);
}
