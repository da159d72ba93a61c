// Tests of include/quadflow/parity_solver.h
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "quadflow/parity_solver.h"

using namespace quadflow;

namespace {

struct Brute {
  bool feasible = false;
  double cost = 0.;
};

// The minimum over every subset of free curves (C <= 20, S <= 32), in Gray-code order: each
// step flips one curve, i.e. XORs its mask of surfaces into the parity mask.
Brute brute_force(const ParityProblem &p) {
  const int C = int(p.segments.size());
  uint32_t parity = 0;
  std::vector<uint32_t> mask;
  std::vector<double> cost;
  for (int j = 0; j < C; ++j) {
    uint32_t m = 0;
    for (size_t i = 0; i < p.surface_curves.size(); ++i)
      for (int c : p.surface_curves[i])
        if (c == j) m ^= 1u << i;
    if (p.segments[j] & 1) parity ^= m;
    if (std::isfinite(p.flip_cost[j])) {
      mask.push_back(m);
      cost.push_back(p.flip_cost[j]);
    }
  }
  Brute best;
  if (parity == 0) return {true, 0.};
  double c = 0.;
  std::vector<uint8_t> on(mask.size(), 0);
  for (unsigned long s = 1; s < (1ul << mask.size()); ++s) {
    const int k = __builtin_ctzl(s);
    parity ^= mask[k];
    c += on[k] ? -cost[k] : cost[k];
    on[k] ^= 1;
    if (parity == 0 && (!best.feasible || c < best.cost)) best = {true, c};
  }
  return best;
}

ParityProblem random_problem(std::mt19937 &rng, bool manifold) {
  ParityProblem p;
  const int S = 1 + int(rng() % 8), C = 1 + int(rng() % 20);
  p.surface_curves.resize(S);
  std::uniform_real_distribution<double> cost(0.1, 2.);
  for (int j = 0; j < C; ++j) {
    p.segments.push_back(1 + int(rng() % 9));
    p.flip_cost.push_back(rng() % 8 == 0 ? kLocked : cost(rng));
    const int kind = int(rng() % 10);
    if (kind == 0) {  // a seam: twice in one surface
      const int s = int(rng() % S);
      p.surface_curves[s].push_back(j);
      p.surface_curves[s].push_back(j);
      continue;
    }
    const int faces = (!manifold && kind >= 8) ? 3 : (kind <= 2 ? 1 : 2);
    for (int f = 0; f < faces; ++f) p.surface_curves[rng() % S].push_back(j);
  }
  return p;
}

void check_against_brute_force(const ParityProblem &p, const ParitySolution &s) {
  const Brute b = brute_force(p);
  CHECK(s.odd_surfaces == odd_surfaces(p, s.flipped));
  double cost = 0.;
  for (int j : s.flipped) cost += p.flip_cost[j];
  CHECK(s.cost == Approx(cost));
  if (b.feasible) {
    REQUIRE(s.status == ParityStatus::Solved);
    CHECK(s.cost == Approx(b.cost).margin(1e-9));
  } else {
    CHECK(s.status == ParityStatus::Infeasible);
    CHECK_FALSE(s.odd_surfaces.empty());
  }
  CHECK(s.lower_bound <= s.cost + 1e-9);
}

}  // namespace

TEST_CASE("solve_parity: two squares sharing a curve", "[parity_solver]") {
  // surface 0: curves 0 1 2 3, surface 1: curves 2 4 5 6 (curve 2 shared), one segment each
  // but curve 2 with two: both surfaces odd; flipping the shared curve fixes both at once
  ParityProblem p;
  p.surface_curves = {{0, 1, 2, 3}, {2, 4, 5, 6}};
  p.segments = {1, 1, 2, 1, 1, 1, 1};
  p.flip_cost = {1., 1., 1.5, 1., 1., 1., 1.};
  const auto s = solve_parity(p);
  CHECK(s.status == ParityStatus::Solved);
  CHECK(s.odd_before == 2);
  CHECK(s.flipped == std::vector<int>{2});
  CHECK(s.cost == Approx(1.5));
  CHECK(s.optimal);
  // a cheaper pair of outer curves beats the shared one
  p.flip_cost[2] = 2.5;
  CHECK(solve_parity(p).cost == Approx(2.));
}

TEST_CASE("solve_parity: seams cancel, degenerate curves and other surfaces do not count",
          "[parity_solver]") {
  // a cylinder's side: curves 0 (bottom circle, 9 segments), 1 (top circle, 8), seam 2 twice
  ParityProblem p;
  p.surface_curves = {{0, 1, 2, 2}};
  p.segments = {9, 8, 5};
  p.flip_cost = {1., 1., 0.01};
  const auto s = solve_parity(p);
  CHECK(s.status == ParityStatus::Solved);
  CHECK(s.flipped.size() == 1);
  CHECK(s.flipped[0] != 2);  // flipping the seam changes nothing

  // a cone's side: the apex is a degenerate curve (no segment, locked), the base circle odd;
  // a second surface (another algorithm's) has no equation, so its curve 5 stays free and
  // unflipped
  ParityProblem cone;
  cone.surface_curves = {{3, 4, 6, 6}};
  cone.segments = {0, 0, 0, 0, 7, 3, 4};
  cone.flip_cost = {1., 1., 1., kLocked, 0.5, 0.2, 0.1};
  const auto c = solve_parity(cone);
  CHECK(c.status == ParityStatus::Solved);
  CHECK(c.flipped == std::vector<int>{4});
  CHECK(c.optimal);
}

TEST_CASE("solve_parity: locked curves can leave a closed shell infeasible", "[parity_solver]") {
  // two surfaces glued along curves 0 and 1; only curve 0 is free; surface 0 also has the
  // locked curve 2 of 1 segment, which it shares with nobody: the total is odd
  ParityProblem p;
  p.surface_curves = {{0, 1, 2}, {0, 1}};
  p.segments = {2, 2, 1};
  p.flip_cost = {1., kLocked, kLocked};
  const auto s = solve_parity(p);
  CHECK(s.status == ParityStatus::Infeasible);
  CHECK(s.odd_surfaces.size() == 1);
  // which surface stays odd is the rule's choice (the fewest free curves), and is said so
  CHECK(s.left_odd_by_rule == 1);
  const auto e = solve_parity_by_elimination(p);
  CHECK(e.status == ParityStatus::Infeasible);
  CHECK(e.odd_surfaces.size() == 1);
}

TEST_CASE("solve_parity: bad input throws", "[parity_solver]") {
  ParityProblem p;
  p.surface_curves = {{0, 1}};
  p.segments = {1, 1};
  p.flip_cost = {1., 0.};
  CHECK_THROWS_AS(solve_parity(p), std::invalid_argument);
  p.flip_cost = {1., 1.};
  p.surface_curves = {{0, 2}};
  CHECK_THROWS_AS(solve_parity(p), std::invalid_argument);
  p.surface_curves = {{0, 1}};
  p.flip_cost = {1.};
  CHECK_THROWS_AS(solve_parity(p), std::invalid_argument);
}

TEST_CASE("solve_parity: optimal against brute force, manifold instances", "[parity_solver]") {
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 1000; ++trial) {
    const ParityProblem p = random_problem(rng, true);
    const ParitySolution s = solve_parity(p);
    check_against_brute_force(p, s);
    if (s.status == ParityStatus::Solved) CHECK(s.optimal);
    if (s.status == ParityStatus::Solved) CHECK(s.left_odd_by_rule == 0);
  }
}

TEST_CASE("solve_parity: optimal against brute force, with non-manifold curves",
          "[parity_solver]") {
  std::mt19937 rng(4051);
  for (int trial = 0; trial < 1000; ++trial) {
    const ParityProblem p = random_problem(rng, false);
    check_against_brute_force(p, solve_parity(p));
  }
}

TEST_CASE("solve_parity_by_elimination: the seed's baseline is exact when enumerated",
          "[parity_solver]") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 1000; ++trial) {
    const ParityProblem p = random_problem(rng, trial % 2 == 0);
    check_against_brute_force(p, solve_parity_by_elimination(p, 20));
  }
}

TEST_CASE("solve_parity_by_elimination: greedy when the null space is large",
          "[parity_solver]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const ParityProblem p = random_problem(rng, false);
    const auto s = solve_parity_by_elimination(p, 0);  // no enumeration at all
    const Brute b = brute_force(p);
    CHECK(s.odd_surfaces == odd_surfaces(p, s.flipped));
    if (b.feasible) {
      CHECK(s.status == ParityStatus::Solved);
      CHECK(s.cost >= b.cost - 1e-9);
      CHECK(s.lower_bound <= b.cost + 1e-9);
    }
  }
}

namespace {

// n x n surfaces on a torus (every curve between two surfaces), a fraction of the curves
// locked and some of them merged away, random segment counts and costs
ParityProblem torus_grid(int n, std::mt19937 &rng) {
  ParityProblem p;
  p.surface_curves.resize(n * n);
  std::uniform_real_distribution<double> cost(0.05, 1.);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int other : {i * n + (j + 1) % n, ((i + 1) % n) * n + j}) {
        const int c = int(p.segments.size());
        p.surface_curves[i * n + j].push_back(c);
        p.surface_curves[other].push_back(c);
        p.segments.push_back(1 + int(rng() % 9));
        p.flip_cost.push_back(rng() % 10 == 0 ? kLocked : cost(rng));
      }
  return p;
}

}  // namespace

TEST_CASE("solve_parity: the sparse matching is proven optimal against the full closure",
          "[parity_solver]") {
  std::mt19937 rng(31);
  ParityOptions full;
  full.nearest_terminals = 1 << 30;
  for (int n : {6, 12, 20, 30}) {
    for (int trial = 0; trial < 3; ++trial) {
      const ParityProblem p = torus_grid(n, rng);
      const ParitySolution sparse = solve_parity(p);
      const ParitySolution dense = solve_parity(p, full);
      INFO("n = " << n << ", odd surfaces " << sparse.odd_before);
      CHECK(sparse.optimal);
      CHECK(dense.optimal);
      CHECK(sparse.cost == Approx(dense.cost).epsilon(1e-12));
      CHECK(sparse.odd_surfaces == dense.odd_surfaces);
      CHECK(sparse.odd_surfaces == odd_surfaces(p, sparse.flipped));
    }
  }
}

TEST_CASE("solve_parity: large components are proven optimal, whatever the first candidates",
          "[parity_solver]") {
  // about 1,800 odd surfaces in one component: above what the full closure can afford, so
  // the proof rests on pricing the pairs left out. Two very different first candidate sets
  // must reach the same proven cost.
  std::mt19937 rng(47);
  for (int trial = 0; trial < 2; ++trial) {
    const ParityProblem p = torus_grid(60, rng);
    ParityOptions few, many;
    few.nearest_terminals = 1;
    many.nearest_terminals = 16;
    const ParitySolution a = solve_parity(p, few), b = solve_parity(p, many);
    INFO("odd surfaces " << a.odd_before);
    CHECK(a.odd_before > 1500);
    CHECK(a.optimal);
    CHECK(b.optimal);
    CHECK(a.lower_bound == Approx(a.cost).epsilon(1e-12));
    CHECK(a.cost == Approx(b.cost).epsilon(1e-12));
    // a surface walled in by locked curves may stay odd: the same one both ways
    CHECK(a.odd_surfaces.size() <= 2);
    CHECK(a.odd_surfaces == b.odd_surfaces);
    CHECK(odd_surfaces(p, a.flipped) == a.odd_surfaces);
  }
}

TEST_CASE("solve_parity: a hub every nearest candidate points to still gets its optimum",
          "[parity_solver]") {
  // four odd surfaces: a hub H (curves 0, 1, 2) and three arms, arm i sharing curve i with H
  // only. With one nearest candidate each, every candidate pair holds H: no perfect matching
  // among them. The optimum flips all three curves (H then has three flipped curves, each
  // arm one): cost 3.
  ParityProblem p;
  p.surface_curves = {{0, 1, 2}, {0}, {1}, {2}};
  p.segments = {1, 1, 1};
  p.flip_cost = {1., 1., 1.};
  ParityOptions one;
  one.nearest_terminals = 1;
  const ParitySolution s = solve_parity(p, one);
  CHECK(s.status == ParityStatus::Solved);
  CHECK(s.odd_before == 4);
  CHECK(s.flipped == std::vector<int>{0, 1, 2});
  CHECK(s.cost == Approx(3.));
  CHECK(s.optimal);
  CHECK(s.odd_surfaces.empty());
}

TEST_CASE("solve_parity: a spent time budget still gives valid flips, not proven optimal",
          "[parity_solver]") {
  std::mt19937 rng(211);
  const ParityProblem p = torus_grid(60, rng);
  const ParitySolution best = solve_parity(p);
  REQUIRE(best.optimal);

  // the T-join: the first round's matching, on one nearest candidate each, unpriced
  ParityOptions spent;
  spent.nearest_terminals = 1;
  spent.time_budget = 1e-12;
  const ParitySolution first = solve_parity(p, spent);
  CHECK_FALSE(first.optimal);
  CHECK(first.status == best.status);
  CHECK(first.odd_surfaces == best.odd_surfaces);
  CHECK(first.odd_surfaces == odd_surfaces(p, first.flipped));
  CHECK(first.cost >= best.cost - 1e-9);
  CHECK(first.lower_bound <= best.cost + 1e-9);

  // the same options with an ample budget: what no budget gives
  ParityOptions ample = spent;
  ample.time_budget = 1e6;
  ParityOptions unbounded = spent;
  unbounded.time_budget = 0.;
  CHECK(solve_parity(p, ample).flipped == solve_parity(p, unbounded).flipped);
  CHECK(solve_parity(p, ample).optimal);

  // the elimination: a 4 x 4 torus has a null space of 2^17 combinations, enumerated
  // 4096 at a time between looks at the clock
  const ParityProblem small = torus_grid(4, rng);
  ParityOptions elimination;
  elimination.use_tjoin = false;
  const ParitySolution exact = solve_parity(small, elimination);
  REQUIRE(exact.optimal);
  elimination.time_budget = 1e-12;
  const ParitySolution cut = solve_parity(small, elimination);
  CHECK_FALSE(cut.optimal);
  CHECK(cut.odd_surfaces == exact.odd_surfaces);
  CHECK(cut.odd_surfaces == odd_surfaces(small, cut.flipped));
  CHECK(cut.cost >= exact.cost - 1e-9);
}
