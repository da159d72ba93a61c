// src/core/chord_quantizer.cpp: integer chord subdivisions by elimination and enumeration.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/chord_quantizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace quadflow {

ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target, const ChordOptions &options)
{
  return quantize_chords(w, N, target, options, TimeBudget(options.time_budget));
}

namespace {

  // [w | N] in reduced row echelon form (small integers: exact in doubles): rows [0, rank)
  // give each pivot chord from the free ones.
  struct ReducedSides {
    std::vector<std::vector<double>> a;  // m by c + 1
    std::vector<int> pivot_col;          // by row, the first `rank` rows
    int rank = 0;
    bool consistent = true;  // false: the sides contradict the pattern
  };

  ReducedSides reduce_sides(const std::vector<std::vector<int>> &w, const std::vector<int> &N)
  {
    constexpr double kTiny = 1e-9, kInconsistent = 1e-6;
    const int m = (int)w.size(), c = (int)w[0].size();
    ReducedSides r;
    r.a.assign(m, std::vector<double>(c + 1));
    auto &a = r.a;
    for(int i = 0; i < m; i++) {
      for(int j = 0; j < c; j++) a[i][j] = w[i][j];
      a[i][c] = N[i];
    }
    int &row = r.rank;
    for(int j = 0; j < c && row < m; j++) {
      int p = row;
      for(int i = row + 1; i < m; i++)
        if(std::abs(a[i][j]) > std::abs(a[p][j])) p = i;
      if(std::abs(a[p][j]) < kTiny) continue;
      std::swap(a[p], a[row]);
      const double d = a[row][j];
      for(double &x : a[row]) x /= d;
      for(int i = 0; i < m; i++) {
        if(i == row || std::abs(a[i][j]) < kTiny) continue;
        const double f = a[i][j];
        for(int k = 0; k <= c; k++) a[i][k] -= f * a[row][k];
      }
      r.pivot_col.push_back(j);
      row++;
    }
    for(int i = row; i < m; i++)
      if(std::abs(a[i][c]) > kInconsistent) r.consistent = false;
    return r;
  }

  // The chords the enumeration runs over (those the side equations leave free and that cross
  // a side), each in [lo, hi]; a chord crossing no side takes its rounded target in s.
  struct FreeChords {
    std::vector<int> cols, lo, hi;
    bool feasible = true;  // false: a side too short for the chords crossing it
  };

  FreeChords free_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                         const std::vector<double> &target, const ReducedSides &r,
                         std::vector<int> &s)
  {
    const int m = (int)w.size(), c = (int)target.size();
    std::vector<char> is_pivot(c, 0);
    for(int j : r.pivot_col) is_pivot[j] = 1;
    FreeChords f;
    for(int j = 0; j < c; j++) {
      if(is_pivot[j]) continue;
      bool crosses = false;
      int ub = std::numeric_limits<int>::max();
      for(int i = 0; i < m; i++) {
        if(!w[i][j]) continue;
        crosses = true;
        // the other chords of side i take one subdivision each at least
        const int others = std::accumulate(w[i].begin(), w[i].end(), 0) - w[i][j];
        ub = std::min(ub, (N[i] - others) / w[i][j]);
      }
      if(!crosses) {
        s[j] = std::max(1, (int)std::lround(target[j]));
        continue;
      }
      if(ub < 1) f.feasible = false;
      f.cols.push_back(j);
      f.lo.push_back(1);
      f.hi.push_back(ub);
    }
    return f;
  }

  // Too many candidates: a window around each target, shrunk until the product fits.
  void shrink_windows(FreeChords &f, const std::vector<double> &target, long max_candidates)
  {
    auto candidates = [&]() {
      double n = 1.;
      for(std::size_t k = 0; k < f.cols.size(); k++) n *= f.hi[k] - f.lo[k] + 1;
      return n;
    };
    for(int half = 1 << 20; candidates() > (double)max_candidates && half >= 1; half /= 2)
      for(std::size_t k = 0; k < f.cols.size(); k++) {
        const int t = (int)std::lround(target[f.cols[k]]);
        f.lo[k] = std::max(f.lo[k], t - half);
        f.hi[k] = std::min(f.hi[k], t + half);
        if(f.lo[k] > f.hi[k]) f.lo[k] = f.hi[k] = std::max(1, std::min(f.hi[k], t));
      }
  }

  // The deviation from the targets (seed, Section 3): sum_j (s_j - t_j)^2 / t_j.
  double chord_score(const std::vector<int> &v, const std::vector<double> &target)
  {
    double e = 0.;
    for(std::size_t j = 0; j < target.size(); j++) {
      const double t = std::max(target[j], 1.);
      e += (v[j] - t) * (v[j] - t) / t;
    }
    return e;
  }

  // The pivot chords of s from the free ones at `at`; false when one is not a positive
  // integer.
  bool pivot_chords(const ReducedSides &r, const FreeChords &f, const std::vector<int> &at,
                    std::vector<int> &s)
  {
    constexpr double kNotInteger = 1e-6;
    const int c = (int)s.size();
    for(int i = 0; i < r.rank; i++) {
      double x = r.a[i][c];
      for(std::size_t k = 0; k < f.cols.size(); k++) x -= r.a[i][f.cols[k]] * at[k];
      // (chords crossing no side have zero columns: they do not enter)
      const long v = std::lround(x);
      if(std::abs(x - v) > kNotInteger || v < 1) return false;
      s[r.pivot_col[i]] = (int)v;
    }
    return true;
  }

}  // namespace

ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target, const ChordOptions &options,
                              const TimeBudget &budget)
{
  ChordSolution best;
  const int m = (int)w.size(), c = (int)target.size();
  if((int)N.size() != m || m == 0 || c == 0) return best;
  for(const auto &row : w)
    if((int)row.size() != c) return best;
  const ReducedSides reduced = reduce_sides(w, N);
  if(!reduced.consistent) return best;
  std::vector<int> s(c, 1);
  FreeChords free = free_chords(w, N, target, reduced, s);
  if(!free.feasible) return best;
  shrink_windows(free, target, options.max_candidates);

  // odometer over the free chords; the pivot chords follow from the reduced system
  std::vector<int> at = free.lo;
  const std::size_t F = free.cols.size();
  for(long tried = 1;; tried++) {
    // a spent budget ends the search once it has a solution to give
    if(tried % ChordOptions::kCandidatesPerCheck == 0 && best.status == ChordStatus::Solved &&
       budget.spent()) {
      best.out_of_time = true;
      break;
    }
    for(std::size_t f = 0; f < F; f++) s[free.cols[f]] = at[f];
    if(pivot_chords(reduced, free, at, s)) {
      const double e = chord_score(s, target);
      if(best.status != ChordStatus::Solved || e < best.score) {
        best.status = ChordStatus::Solved;
        best.s = s;
        best.score = e;
      }
    }
    std::size_t f = 0;
    for(; f < F; f++) {
      if(++at[f] <= free.hi[f]) break;
      at[f] = free.lo[f];
    }
    if(f == F) break;
  }
  return best;
}

std::vector<double> chord_targets(const Pattern &p, const std::vector<int> &N)
{
  const double per_edge =
    (double)std::accumulate(N.begin(), N.end(), 0) / std::max<std::size_t>(1, p.boundary.size());
  std::vector<double> t(p.chord_count);
  for(int j = 0; j < p.chord_count; j++) t[j] = std::max(1., p.chord_width[j] * per_edge);
  return t;
}

PatternMatch match_pattern(const PatternCatalogue &catalogue, const std::vector<int> &N,
                           int corners, const ChordOptions &options)
{
  const TimeBudget budget(options.time_budget);
  PatternMatch best;
  int best_irregular = std::numeric_limits<int>::max();
  const int m = (int)N.size();
  for(int k = 0; k < (int)catalogue.patterns.size(); k++) {
    const Pattern &p = catalogue.patterns[k];
    if((int)p.corners.size() != corners || p.side_count() != m) continue;
    const int irregular = p.irregular + (int)p.boundary_irregular.size();
    if(irregular > best_irregular) continue;
    for(int r = 0; r < m && !(best.pattern >= 0 && budget.spent()); r++) {
      std::vector<int> rotated(m);
      for(int i = 0; i < m; i++) rotated[i] = N[(i + r) % m];
      const ChordSolution sol =
          quantize_chords(p.w, rotated, chord_targets(p, rotated), options, budget);
      if(sol.status != ChordStatus::Solved) continue;
      if(irregular < best_irregular || sol.score < best.score) {
        best_irregular = irregular;
        best.pattern = k;
        best.rotation = r;
        best.s = sol.s;
        best.score = sol.score;
      }
    }
  }
  return best;
}

std::vector<int> sides_between(int total, const std::vector<int> &corners)
{
  const int m = (int)corners.size();
  if(m <= 1) return {total};
  std::vector<int> N(m);
  for(int i = 0; i < m; i++) N[i] = (corners[(i + 1) % m] - corners[i] + total) % total;
  return N;
}

namespace {

  // the subsets of {0 .. n-1} with k elements, each as ascending indices, in lexicographic
  // order; `visit` returns false to stop
  template <class Visit> void each_subset(int n, int k, Visit visit)
  {
    std::vector<int> pick(k);
    std::iota(pick.begin(), pick.end(), 0);
    while(k <= n) {
      if(!visit(pick)) return;
      int i = k - 1;
      while(i >= 0 && pick[i] == n - k + i) i--;
      if(i < 0) return;
      pick[i]++;
      for(int j = i + 1; j < k; j++) pick[j] = pick[j - 1] + 1;
    }
  }

  // the corners kept when `dropped` (ascending indices) are flattened
  std::vector<int> kept_corners(int m, const std::vector<int> &dropped)
  {
    std::vector<int> kept;
    for(int i = 0, d = 0; i < m; i++) {
      if(d < (int)dropped.size() && dropped[d] == i)
        d++;
      else
        kept.push_back(i);
    }
    return kept;
  }

}  // namespace

FlattenedMatch match_pattern_flattening(const PatternCatalogue &catalogue, int total,
                                        const std::vector<int> &corners,
                                        const std::vector<double> &turn,
                                        const FlattenOptions &options)
{
  const TimeBudget budget(options.chords.time_budget);
  const int m = (int)corners.size();
  FlattenedMatch best;
  // (irregular vertices, summed turn flattened, score) of the best so far
  std::tuple<int, double, double> best_key{std::numeric_limits<int>::max(), 0., 0.};
  const int fewest = std::max(1, m - options.max_corners);
  for(int k = fewest; k <= std::min(m, options.most_flattened); k++) {
    each_subset(m, k, [&](const std::vector<int> &dropped) {
      if(best.match.pattern >= 0 && budget.spent()) return false;
      double flattened = 0.;
      for(int i : dropped) {
        if(turn[i] > options.most_turn) return true;
        flattened += turn[i];
      }
      const std::vector<int> kept = kept_corners(m, dropped);
      std::vector<int> at;
      for(int i : kept) at.push_back(corners[i]);
      ChordOptions chords = options.chords;
      chords.time_budget = budget.left();
      const PatternMatch match =
        match_pattern(catalogue, sides_between(total, at), (int)kept.size(), chords);
      if(match.pattern < 0) return true;
      const Pattern &p = catalogue.patterns[match.pattern];
      const std::tuple<int, double, double> key{
        p.irregular + (int)p.boundary_irregular.size(), flattened, match.score};
      if(key < best_key) {
        best_key = key;
        best = {match, kept};
      }
      return true;
    });
    if(best.match.pattern >= 0) break;
  }
  return best;
}

}  // namespace quadflow
