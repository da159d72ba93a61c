// Solve time of the parity solver on generated incidence matrices, from 10^2 to 10^5 surfaces:
// grid-like models (an n x n quad grid of surfaces on a closed torus, every curve between two
// surfaces; with diagonals, three curves per surface: 3 x 10^5 curves at 10^5 surfaces, as
// issue #3 asks) and random planar ones (the same grid with random curves merged away, so that
// surfaces have 3 to 8 neighbours), with random segment counts and costs.
//
//   build/benchmarks/parity_bench [max_surfaces [nearest_terminals]]   (default 100000, 5)
//
// Prints one line per instance: surfaces, curves, odd surfaces, flips, cost, optimal, seconds,
// and the seed's elimination baseline where its dense system is small enough.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "quadflow/parity_solver.h"

using namespace quadflow;

namespace {

// n x n surfaces on a torus: curve (i, j, h) between (i, j) and (i, j+1), (i, j, v) between
// (i, j) and (i+1, j). merge_fraction of the curves are dropped, merging their two surfaces
// (union-find), which keeps the dual planar-like with larger, irregular faces.
ParityProblem grid(int n, double merge_fraction, bool diagonals, std::mt19937 &rng) {
  const int S = n * n;
  std::vector<int> parent(S);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  struct Curve { int a, b; };
  std::vector<Curve> curves;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      curves.push_back({i * n + j, i * n + (j + 1) % n});
      curves.push_back({i * n + j, ((i + 1) % n) * n + j});
      if (diagonals) curves.push_back({i * n + j, ((i + 1) % n) * n + (j + 1) % n});
    }
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<char> kept(curves.size(), 1);
  for (size_t c = 0; c < curves.size(); ++c)
    if (u(rng) < merge_fraction) {
      const int a = find(curves[c].a), b = find(curves[c].b);
      if (a != b) {
        parent[a] = b;
        kept[c] = 0;
      }
    }
  std::vector<int> id(S, -1);
  int surfaces = 0;
  for (int s = 0; s < S; ++s)
    if (id[find(s)] < 0) id[find(s)] = surfaces++;
  ParityProblem p;
  p.surface_curves.resize(surfaces);
  std::uniform_real_distribution<double> cost(0.05, 1.);
  for (size_t c = 0; c < curves.size(); ++c) {
    if (!kept[c]) continue;
    const int j = int(p.segments.size());
    p.surface_curves[id[find(curves[c].a)]].push_back(j);
    p.surface_curves[id[find(curves[c].b)]].push_back(j);
    p.segments.push_back(1 + int(rng() % 12));
    p.flip_cost.push_back(cost(rng));
  }
  return p;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char **argv) {
  const int max_surfaces = argc > 1 ? std::atoi(argv[1]) : 100000;
  ParityOptions options;
  if (argc > 2) options.nearest_terminals = std::atoi(argv[2]);
  std::mt19937 rng(12345);
  std::printf("| kind | surfaces | curves | odd | flips | cost | optimal | solve_parity (s) "
              "| elimination (s) | elimination cost |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string kind : {"grid", "grid with diagonals", "random planar"}) {
    for (int n : {10, 32, 100, 316}) {
      if (n * n > max_surfaces) continue;
      const ParityProblem p =
          grid(n, kind == "random planar" ? 0.35 : 0., kind == "grid with diagonals", rng);
      auto t0 = std::chrono::steady_clock::now();
      const ParitySolution s = solve_parity(p, options);
      const double t = seconds_since(t0);
      char elim[64] = "-", elim_cost[64] = "-";
      if (p.surface_curves.size() * p.segments.size() <= 4e7) {  // dense bits: <= 5 MB
        t0 = std::chrono::steady_clock::now();
        const ParitySolution e = solve_parity_by_elimination(p, 16);
        std::snprintf(elim, sizeof elim, "%.4f", seconds_since(t0));
        std::snprintf(elim_cost, sizeof elim_cost, "%.3f", e.cost);
      }
      std::printf("| %s | %zu | %zu | %d | %zu | %.3f | %s | %.4f | %s | %s |\n", kind.c_str(),
                  p.surface_curves.size(), p.segments.size(), s.odd_before, s.flipped.size(),
                  s.cost, s.optimal ? "yes" : "no", t, elim, elim_cost);
      std::fflush(stdout);
    }
  }
  return 0;
}
