// fuzz/fuzz_pattern_reader.cpp: any text given to the pattern reader gives a pattern or an
// error naming a line, never a crash; a pattern it accepts can be refined and placed.
// SPDX-License-Identifier: GPL-2.0-or-later
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz_input.h"
#include "quadflow/chord_quantizer.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"

void fuzz::fail(const char *what)
{
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
  if(size > 4096) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
  const quadflow::PatternReading r = quadflow::read_pattern(in, "fuzz.pat");
  if(!r.error.empty()) {
    if(r.error.rfind("fuzz.pat:", 0) != 0) fuzz::fail("an error without file and line");
    return 0;
  }
  const quadflow::Pattern &p = r.pattern;
  if(p.chord_count > 64 || p.quads.size() > 256) return 0;
  // every chord at 1 and at 2: sides as the w rows say, boundary nodes their sum
  for(int k = 1; k <= 2; k++) {
    const std::vector<int> s(p.chord_count, k);
    std::vector<int> N(p.side_count(), 0);
    int total = 0;
    for(int i = 0; i < p.side_count(); i++) {
      for(int j = 0; j < p.chord_count; j++) N[i] += p.w[i][j] * s[j];
      total += N[i];
    }
    const quadflow::PatternMesh m = quadflow::pattern_mesh(p, s);
    if(m.boundary_nodes != total) fuzz::fail("boundary nodes differ from the side sums");
    std::vector<Eigen::Vector2d> circle(total);
    for(int b = 0; b < total; b++) circle[b] = Eigen::Vector2d(b, b * b);
    quadflow::harmonic_positions(m, circle);
    const auto sol = quadflow::quantize_chords(p.w, N, quadflow::chord_targets(p, N));
    if(sol.status != quadflow::ChordStatus::Solved) fuzz::fail("a refinement not solved back");
  }
  const quadflow::Pattern q = quadflow::mirrored(p);
  if(q.chord_count != p.chord_count) fuzz::fail("the mirror image has other chords");
  return 0;
}
