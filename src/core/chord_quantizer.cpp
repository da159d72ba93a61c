// src/core/chord_quantizer.cpp: integer chord subdivisions by elimination and enumeration.
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/chord_quantizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace quadflow {

ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target, const ChordOptions &options)
{
  return quantize_chords(w, N, target, options, TimeBudget(options.time_budget));
}

ChordSolution quantize_chords(const std::vector<std::vector<int>> &w, const std::vector<int> &N,
                              const std::vector<double> &target, const ChordOptions &options,
                              const TimeBudget &budget)
{
  ChordSolution best;
  const int m = (int)w.size(), c = (int)target.size();
  if((int)N.size() != m || m == 0 || c == 0) return best;
  for(const auto &row : w)
    if((int)row.size() != c) return best;

  // Gauss-Jordan elimination of [w | N] (small integers: exact in doubles)
  std::vector<std::vector<double>> a(m, std::vector<double>(c + 1));
  for(int i = 0; i < m; i++) {
    for(int j = 0; j < c; j++) a[i][j] = w[i][j];
    a[i][c] = N[i];
  }
  const double tiny = 1e-9;
  std::vector<int> pivot_col;  // by row of the reduced system
  int row = 0;
  for(int j = 0; j < c && row < m; j++) {
    int p = row;
    for(int i = row + 1; i < m; i++)
      if(std::abs(a[i][j]) > std::abs(a[p][j])) p = i;
    if(std::abs(a[p][j]) < tiny) continue;
    std::swap(a[p], a[row]);
    const double d = a[row][j];
    for(double &x : a[row]) x /= d;
    for(int i = 0; i < m; i++) {
      if(i == row || std::abs(a[i][j]) < tiny) continue;
      const double f = a[i][j];
      for(int k = 0; k <= c; k++) a[i][k] -= f * a[row][k];
    }
    pivot_col.push_back(j);
    row++;
  }
  for(int i = row; i < m; i++)
    if(std::abs(a[i][c]) > 1e-6) return best;  // the sides contradict the pattern

  std::vector<char> is_pivot(c, 0);
  for(int j : pivot_col) is_pivot[j] = 1;
  std::vector<int> s(c, 1), free_cols;
  std::vector<int> lo, hi;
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
    if(ub < 1) return best;
    free_cols.push_back(j);
    lo.push_back(1);
    hi.push_back(ub);
  }
  // too many candidates: a window around each target, shrunk until the product fits
  auto candidates = [&]() {
    double n = 1.;
    for(std::size_t f = 0; f < free_cols.size(); f++) n *= hi[f] - lo[f] + 1;
    return n;
  };
  for(int half = 1 << 20; candidates() > (double)options.max_candidates && half >= 1;
      half /= 2)
    for(std::size_t f = 0; f < free_cols.size(); f++) {
      const int t = (int)std::lround(target[free_cols[f]]);
      lo[f] = std::max(lo[f], t - half);
      hi[f] = std::min(hi[f], t + half);
      if(lo[f] > hi[f]) lo[f] = hi[f] = std::max(1, std::min(hi[f], t));
    }

  auto score = [&](const std::vector<int> &v) {
    double e = 0.;
    for(int j = 0; j < c; j++) {
      const double t = std::max(target[j], 1.);
      e += (v[j] - t) * (v[j] - t) / t;
    }
    return e;
  };
  // odometer over the free chords; the pivot chords follow from the reduced system
  std::vector<int> at = lo;
  const std::size_t F = free_cols.size();
  for(long tried = 1;; tried++) {
    // a spent budget ends the search once it has a solution to give
    if(tried % ChordOptions::kCandidatesPerCheck == 0 && best.status == ChordStatus::Solved &&
       budget.spent()) {
      best.out_of_time = true;
      break;
    }
    for(std::size_t f = 0; f < F; f++) s[free_cols[f]] = at[f];
    bool ok = true;
    for(int i = 0; i < row && ok; i++) {
      double x = a[i][c];
      for(std::size_t f = 0; f < F; f++) x -= a[i][free_cols[f]] * at[f];
      // (chords crossing no side have zero columns: they do not enter)
      const long r = std::lround(x);
      if(std::abs(x - r) > 1e-6 || r < 1) ok = false;
      else
        s[pivot_col[i]] = (int)r;
    }
    if(ok) {
      const double e = score(s);
      if(best.status != ChordStatus::Solved || e < best.score) {
        best.status = ChordStatus::Solved;
        best.s = s;
        best.score = e;
      }
    }
    std::size_t f = 0;
    for(; f < F; f++) {
      if(++at[f] <= hi[f]) break;
      at[f] = lo[f];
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

}  // namespace quadflow
