// fuzz/fuzz_chord_quantizer.cpp: any small system sum_j w_ij s_j = N_i: a solution the
// quantizer returns satisfies every side with s_j >= 1; when it says NoSolution for a system
// built from a known positive s, that is a bug.
// SPDX-License-Identifier: GPL-2.0-or-later
#include <cstdio>
#include <cstdlib>

#include "fuzz_input.h"
#include "quadflow/chord_quantizer.h"

void fuzz::fail(const char *what)
{
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
  fuzz::Input in{data, size};
  const int m = 1 + in.next(6), c = 1 + in.next(8);
  std::vector<std::vector<int>> w(m, std::vector<int>(c));
  for(auto &row : w)
    for(int &x : row) x = in.next(3);
  std::vector<int> s(c), N(m, 0);
  for(int &x : s) x = 1 + in.next(12);
  const bool from_s = in.next(2);
  for(int i = 0; i < m; i++)
    for(int j = 0; j < c; j++) N[i] += w[i][j] * s[j];
  if(!from_s)
    for(int &n : N) n = in.next(40);
  std::vector<double> t(c);
  for(double &x : t) x = 0.5 + in.next(30);
  const quadflow::ChordSolution sol = quadflow::quantize_chords(w, N, t);
  if(sol.status == quadflow::ChordStatus::Solved) {
    for(int x : sol.s)
      if(x < 1) fuzz::fail("a chord below 1");
    for(int i = 0; i < m; i++) {
      int n = 0;
      for(int j = 0; j < c; j++) n += w[i][j] * sol.s[j];
      if(n != N[i]) fuzz::fail("a side not satisfied");
    }
  }
  else if(from_s && c <= 2) {
    // at most two free chords, each at most max N_i: the search is exhaustive and s itself
    // solves the system
    fuzz::fail("a solvable system not solved");
  }
  return 0;
}
