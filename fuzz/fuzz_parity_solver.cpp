// fuzz/fuzz_parity_solver.cpp: small parity problems of any shape (seams, curves of one or
// three surfaces, locked curves): the solver's flips make every surface even when it says
// Solved, leave exactly the surfaces it names odd when it says Infeasible, and never cost
// more than the seed's elimination baseline.
// SPDX-License-Identifier: GPL-2.0-or-later
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fuzz_input.h"
#include "quadflow/parity_solver.h"

void fuzz::fail(const char *what)
{
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
  fuzz::Input in{data, size};
  quadflow::ParityProblem p;
  const int S = 1 + in.next(12), C = 1 + in.next(24);
  p.surface_curves.resize(S);
  for(int j = 0; j < C; j++) {
    p.segments.push_back(1 + in.next(9));
    const int c = in.next(8);
    p.flip_cost.push_back(c == 0 ? quadflow::kLocked : 0.05 * c + 0.01 * in.next(5));
    const int faces = in.next(4);  // 0 (a free curve), 1, 2 or 3 surfaces
    for(int k = 0; k < faces; k++) p.surface_curves[in.next(S)].push_back(j);
    if(in.next(6) == 0) p.surface_curves[in.next(S)].push_back(j);  // a seam, maybe
  }
  const quadflow::ParitySolution s = quadflow::solve_parity(p);
  const std::vector<int> odd = quadflow::odd_surfaces(p, s.flipped);
  if(s.status == quadflow::ParityStatus::Solved && !odd.empty())
    fuzz::fail("Solved but a surface is odd");
  if(s.status == quadflow::ParityStatus::Infeasible && odd != s.odd_surfaces)
    fuzz::fail("Infeasible names other surfaces than those left odd");
  for(int j : s.flipped)
    if(std::isinf(p.flip_cost[j])) fuzz::fail("a locked curve flipped");
  if(s.status == quadflow::ParityStatus::Solved) {
    const quadflow::ParitySolution e = quadflow::solve_parity_by_elimination(p);
    if(e.status == quadflow::ParityStatus::Solved && s.cost > e.cost + 1e-9)
      fuzz::fail("costlier than the seed's elimination");
    if(s.lower_bound > s.cost + 1e-9) fuzz::fail("a lower bound above the cost");
    if(C <= 12) {
      // brute force over every set of free curves
      double best = INFINITY;
      for(int mask = 0; mask < (1 << C); mask++) {
        std::vector<int> flips;
        double cost = 0.;
        for(int j = 0; j < C; j++)
          if(mask >> j & 1) {
            flips.push_back(j);
            cost += p.flip_cost[j];
          }
        if(std::isinf(cost) || cost >= best) continue;
        if(quadflow::odd_surfaces(p, flips).empty()) best = cost;
      }
      if(s.cost > best + 1e-9 && s.optimal) fuzz::fail("claimed optimal, is not");
      if(s.cost < best - 1e-9) fuzz::fail("cheaper than the brute-force optimum");
    }
  }
  return 0;
}
