// Tests of include/quadflow/pattern.h, pattern_catalogue.h, chord_quantizer.h, pattern_mesh.h
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "quadflow/chord_quantizer.h"
#include "quadflow/pattern_catalogue.h"
#include "quadflow/pattern_mesh.h"
#include "quadflow/surface_shape.h"

using quadflow::Pattern;

namespace {

const quadflow::PatternCatalogue &catalogue()
{
  static const quadflow::CatalogueReading c = quadflow::builtin_patterns();
  return c.catalogue;
}

const Pattern &named(const std::string &name)
{
  for(const Pattern &p : catalogue().patterns)
    if(p.name == name) return p;
  FAIL("no pattern " << name);
  throw 0;
}

std::vector<int> sides_of(const Pattern &p, const std::vector<int> &s)
{
  std::vector<int> N(p.side_count(), 0);
  for(int i = 0; i < p.side_count(); i++)
    for(int j = 0; j < p.chord_count; j++) N[i] += p.w[i][j] * s[j];
  return N;
}

// valence (number of quads) of every node of a mesh
std::vector<int> quads_at(const quadflow::PatternMesh &m)
{
  std::vector<int> n(m.node_count, 0);
  for(const auto &q : m.quads)
    for(int v : q) n[v]++;
  return n;
}

// directed edges used once
std::set<std::pair<int, int>> open_edges(const quadflow::PatternMesh &m)
{
  std::map<std::pair<int, int>, int> uses;
  for(const auto &q : m.quads)
    for(int k = 0; k < 4; k++) uses[{q[k], q[(k + 1) % 4]}]++;
  std::set<std::pair<int, int>> open;
  for(const auto &[e, n] : uses) {
    REQUIRE(n == 1);  // one orientation: no directed edge twice
    if(!uses.count({e.second, e.first})) open.insert(e);
  }
  return open;
}

double area(const std::vector<Eigen::Vector2d> &x, const std::array<int, 4> &q)
{
  double a = 0.;
  for(int k = 0; k < 4; k++) {
    const auto &u = x[q[k]], &v = x[q[(k + 1) % 4]];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a / 2.;
}

quadflow::PatternReading read_text(const std::string &text)
{
  std::istringstream in(text);
  return quadflow::read_pattern(in, "test.pat");
}

}  // namespace

TEST_CASE("builtin_patterns: the seed's nine kinds and more, all valid", "[patterns]")
{
  const quadflow::CatalogueReading c = quadflow::builtin_patterns();
  for(const auto &e : c.errors) FAIL_CHECK(e);
  CHECK(c.errors.empty());
  std::map<int, int> by_corners;
  for(const Pattern &p : c.catalogue.patterns) by_corners[(int)p.corners.size()]++;
  // the seed's Figure 2: four patterns with 4 corners, one each with 3, 5, 0, 1, 2
  for(int m = 0; m <= 5; m++) CHECK(by_corners[m] >= 1);
  CHECK(by_corners[4] >= 4);
  CHECK(named("quad4").irregular == 0);
  CHECK(named("tri3").irregular == 1);
  CHECK(named("pent5").irregular == 1);
  CHECK(named("disk0").irregular == 4);
  CHECK(named("lens2").irregular == 2);
  CHECK(named("drop1").irregular == 3);
  // the mirror image of an asymmetric pattern is in the catalogue too
  CHECK(named("quad4-l~").w.size() == 4);
  // issue 21: disks with 6 to 8 convex corners, m - 4 vertices of valence 5, and none with
  // more corners than kMostDiskCorners (likely_pattern predicts one for kMostSeedDiskCorners)
  CHECK(named("hex6").irregular == 2);
  CHECK(named("hept7").irregular == 3);
  CHECK(named("oct8").irregular == 4);
  for(int m = 6; m <= quadflow::kMostDiskCorners; m++) CHECK(by_corners[m] >= 1);
  CHECK(by_corners.rbegin()->first == quadflow::kMostDiskCorners);
}

TEST_CASE("match_pattern: six, seven and eight convex corners", "[patterns]")
{
  // {sides, the pattern expected}: a hexagon and an octagon of equal sides, a heptagon whose
  // sides through hept7's glued nodes are longer
  const std::vector<std::pair<std::vector<int>, std::string>> faces = {
    {{4, 4, 4, 4, 4, 4}, "hex6"},
    {{6, 4, 4, 8, 4, 4, 6}, "hept7"},
    {{6, 6, 6, 6, 6, 6, 6, 6}, "oct8"}};
  for(const auto &[N, name] : faces) {
    INFO(name);
    const int m = (int)N.size();
    const quadflow::PatternMatch match = quadflow::match_pattern(catalogue(), N, m);
    REQUIRE(match.pattern >= 0);
    const Pattern &p = catalogue().patterns[match.pattern];
    CHECK(p.name.rfind(name, 0) == 0);
    // the chords give each side of the face its count (pattern side i on face side i + r)
    const std::vector<int> got = sides_of(p, match.s);
    for(int i = 0; i < m; i++) CHECK(got[i] == N[(i + match.rotation) % m]);
  }
  // the octagon's short sides (two chords each) pair up: 2 + 8 against 2 + 2 has no solution
  CHECK(quadflow::match_pattern(catalogue(), {14, 8, 14, 2, 11, 26, 11, 2}, 8).pattern < 0);
}

TEST_CASE("complete_pattern: tri3 of the style sketch, chords and w_ij", "[patterns]")
{
  const Pattern &p = named("tri3");
  REQUIRE(p.chord_count == 3);
  CHECK(p.w == std::vector<std::vector<int>>{{1, 1, 0}, {1, 0, 1}, {0, 1, 1}});
  // seed, equation (1): N_1 = s_1 + s_2 and so on
  CHECK(sides_of(p, {2, 3, 4}) == std::vector<int>{5, 6, 7});
}

TEST_CASE("sliver3: a three-corner sliver whose short side is one segment", "[patterns]")
{
  const Pattern &p = named("sliver3");
  REQUIRE(p.chord_count == 4);
  CHECK(p.w == std::vector<std::vector<int>>{{1, 0, 0, 0}, {1, 1, 1, 0}, {0, 1, 1, 2}});
  CHECK(p.irregular == 2);
  CHECK(p.boundary_irregular.size() == 1);
  CHECK(named("sliver3~").boundary_irregular.size() == 1);
  // a sliver of U_Joint_2 (benchmarks/step): sides 1, 7, 8 around its tip; tri3 needs each
  // side shorter than the two others together, in segments, and at least 2
  quadflow::PatternCatalogue catalogue = quadflow::builtin_patterns().catalogue;
  for(const std::vector<int> &N : {std::vector<int>{1, 7, 8}, {8, 1, 7}, {1, 8, 7}}) {
    const quadflow::PatternMatch match = quadflow::match_pattern(catalogue, N, 3);
    INFO(N[0] << " " << N[1] << " " << N[2]);
    REQUIRE(match.pattern >= 0);
    CHECK(catalogue.patterns[match.pattern].name.rfind("sliver3", 0) == 0);
  }
  // where tri3 solves, it is taken (fewer irregular vertices)
  const quadflow::PatternMatch tri = quadflow::match_pattern(catalogue, {4, 7, 7}, 3);
  REQUIRE(tri.pattern >= 0);
  CHECK(catalogue.patterns[tri.pattern].name == "tri3");
}

TEST_CASE("sides_between: the segments from each corner to the next", "[patterns]")
{
  CHECK(quadflow::sides_between(12, {0, 3, 6, 9}) == std::vector<int>{3, 3, 3, 3});
  CHECK(quadflow::sides_between(12, {2, 5, 11}) == std::vector<int>{3, 6, 3});
  // no corner or one: the whole loop
  CHECK(quadflow::sides_between(10, {4}) == std::vector<int>{10});
  CHECK(quadflow::sides_between(10, {}) == std::vector<int>{10});
}

namespace {

  // the flattened match solves the sides between the corners it keeps
  void check_flattened(const quadflow::FlattenedMatch &f, int total,
                       const std::vector<int> &corners)
  {
    REQUIRE(f.match.pattern >= 0);
    std::vector<int> at;
    for(int i : f.kept) at.push_back(corners[i]);
    const std::vector<int> N = quadflow::sides_between(total, at);
    const Pattern &p = catalogue().patterns[f.match.pattern];
    REQUIRE(p.side_count() == (int)N.size());
    const std::vector<int> got = sides_of(p, f.match.s);
    for(int i = 0; i < (int)N.size(); i++)
      CHECK(got[i] == N[(i + f.match.rotation) % N.size()]);
  }

}  // namespace

TEST_CASE("match_pattern_flattening: weak corners taken as flat where no pattern fits",
          "[patterns]")
{
  // a sliver triangle of sides 2, 4, 2 (Block.stp, ellipses.brep): tri3 needs each side
  // shorter than the two others together; without corner 0, the corner between the two short
  // sides, it is a half disk of sides 4 and 4 (lens2)
  const std::vector<int> tip{0, 2, 6};
  REQUIRE(quadflow::match_pattern(catalogue(), quadflow::sides_between(8, tip), 3).pattern < 0);
  const quadflow::FlattenedMatch lens =
    quadflow::match_pattern_flattening(catalogue(), 8, tip, {1.2, 2.5, 2.5});
  check_flattened(lens, 8, tip);
  CHECK(lens.kept == std::vector<int>{1, 2});
  CHECK(catalogue().patterns[lens.match.pattern].name == "lens2");
  // a corner turning more than most_turn stays one: then nothing fits
  CHECK(quadflow::match_pattern_flattening(catalogue(), 8, tip, {2.0, 2.5, 2.5})
          .match.pattern < 0);
  quadflow::FlattenOptions sharp;
  sharp.most_turn = 2.1;
  CHECK(quadflow::match_pattern_flattening(catalogue(), 8, tip, {2.0, 2.5, 2.5}, sharp)
          .kept == std::vector<int>{1, 2});

  // a hexagon of sides of 2 (hex6 needs 4 on two): corners flattened until one fits, never
  // more than most_flattened
  const std::vector<int> hexagon{0, 2, 4, 6, 8, 10};
  const std::vector<double> turns{1.1, 1.0, 1.1, 1.1, 1.05, 1.1};
  REQUIRE(quadflow::match_pattern(catalogue(), quadflow::sides_between(12, hexagon), 6)
            .pattern < 0);
  const quadflow::FlattenedMatch hex =
    quadflow::match_pattern_flattening(catalogue(), 12, hexagon, turns);
  check_flattened(hex, 12, hexagon);
  CHECK(hex.kept.size() >= 4);
  CHECK(hex.kept.size() < 6);
  quadflow::FlattenOptions one;
  one.most_flattened = 1;
  const quadflow::FlattenedMatch hex1 =
    quadflow::match_pattern_flattening(catalogue(), 12, hexagon, turns, one);
  CHECK(hex1.match.pattern < 0);  // no five-cornered layout takes 4, 2, 2, 2, 2
  // two opposite corners flattened: a quad of sides 4, 2, 4, 2 (quad4, no irregular vertex);
  // of the three opposite pairs, the one turning least (corners 1 and 4, not the first found)
  CHECK(catalogue().patterns[hex.match.pattern].name == "quad4");
  CHECK(hex.kept == std::vector<int>{0, 2, 3, 5});

  // more corners than max_corners: at least the surplus flattened
  std::vector<int> twelve;
  for(int k = 0; k < 12; k++) twelve.push_back(3 * k);
  const quadflow::FlattenedMatch many = quadflow::match_pattern_flattening(
    catalogue(), 36, twelve, std::vector<double>(12, 0.6), {{}, 4, 1.75, 8});
  check_flattened(many, 36, twelve);
  CHECK(many.kept.size() == 8);
  CHECK(catalogue().patterns[many.match.pattern].name == "oct8");
  CHECK(quadflow::match_pattern_flattening(catalogue(), 36, twelve,
                                           std::vector<double>(12, 0.6), {{}, 3, 1.75, 8})
          .match.pattern < 0);
}

TEST_CASE("mirrored: reverses the sides and keeps the layout valid", "[patterns]")
{
  const Pattern &p = named("quad4-l");
  const Pattern r = quadflow::mirrored(p);
  CHECK(r.chord_count == p.chord_count);
  CHECK(r.irregular == p.irregular);
  // side i of the mirror image is side (m - 1 - i) of the original, for the same chords
  std::vector<int> s = {1, 2, 3, 1, 2, 1};
  REQUIRE(r.w.size() == 4);
  // the side counts of the mirror are those of the original in reverse order, for some
  // chord vector: check that the solution sets match by solving one from the other
  const std::vector<int> N = sides_of(p, s);
  const std::vector<int> reversed = {N[3], N[2], N[1], N[0]};
  const auto sol = quadflow::quantize_chords(r.w, reversed, quadflow::chord_targets(r, reversed));
  CHECK(sol.status == quadflow::ChordStatus::Solved);
}

TEST_CASE("pattern_mesh: every pattern over many side counts", "[patterns]")
{
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> chord(1, 7);
  int meshes = 0;
  for(const Pattern &p : catalogue().patterns) {
    for(int trial = 0; trial < 60; trial++) {
      std::vector<int> s(p.chord_count);
      for(int &x : s) x = chord(rng);
      const std::vector<int> N = sides_of(p, s);
      // the quantizer finds a solution with exactly these side counts
      const auto sol = quadflow::quantize_chords(p.w, N, quadflow::chord_targets(p, N));
      INFO(p.name << " trial " << trial);
      REQUIRE(sol.status == quadflow::ChordStatus::Solved);
      CHECK(sides_of(p, sol.s) == N);
      for(int x : sol.s) CHECK(x >= 1);

      const quadflow::PatternMesh m = quadflow::pattern_mesh(p, sol.s);
      const int total = std::accumulate(N.begin(), N.end(), 0);
      REQUIRE(m.boundary_nodes == total);
      // the boundary loop is nodes 0..total-1 in order, counter-clockwise
      std::set<std::pair<int, int>> loop;
      for(int b = 0; b < total; b++) loop.insert({b, (b + 1) % total});
      CHECK(open_edges(m) == loop);
      // a disk: V - E + F = 1
      std::set<std::pair<int, int>> edges;
      for(const auto &q : m.quads)
        for(int k = 0; k < 4; k++)
          edges.insert({std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4])});
      CHECK(m.node_count - (int)edges.size() + (int)m.quads.size() == 1);
      // corners: one quad at each pattern corner, two at every other boundary node; the
      // interior irregular nodes are exactly the pattern's
      const std::vector<int> n = quads_at(m);
      std::set<int> corner_nodes, three;
      for(int c : p.corners) corner_nodes.insert(m.layout_node[p.boundary[c]]);
      for(int v : p.boundary_irregular) three.insert(m.layout_node[v]);
      int irregular = 0;
      for(int v = 0; v < m.node_count; v++) {
        if(v < total) CHECK(n[v] == (corner_nodes.count(v) ? 1 : (three.count(v) ? 3 : 2)));
        else if(n[v] != 4) irregular++;
      }
      CHECK(irregular == p.irregular);
      // side i runs from corner i to corner i+1 with N_i segments
      if(p.corners.size() >= 2) {
        int at = 0;
        for(int i = 0; i < p.side_count(); i++) {
          CHECK(corner_nodes.count(at) == 1);
          at += N[i];
        }
      }
      // on a convex boundary (a circle), the harmonic placement folds no quad
      std::vector<Eigen::Vector2d> circle(total);
      for(int b = 0; b < total; b++)
        circle[b] = Eigen::Vector2d(std::cos(2 * M_PI * b / total), std::sin(2 * M_PI * b / total));
      const auto x = quadflow::harmonic_positions(m, circle);
      for(const auto &q : m.quads) CHECK(area(x, q) > 0.);
      meshes++;
    }
  }
  CHECK(meshes == 60 * (int)catalogue().patterns.size());
}

TEST_CASE("quantize_chords: no solution is a clean result", "[patterns]")
{
  using quadflow::ChordStatus;
  const Pattern &quad = named("quad4"), &tri = named("tri3"), &pent = named("pent5");
  auto solve = [](const Pattern &p, const std::vector<int> &N) {
    return quadflow::quantize_chords(p.w, N, quadflow::chord_targets(p, N)).status;
  };
  CHECK(solve(quad, {4, 3, 4, 3}) == ChordStatus::Solved);
  CHECK(solve(quad, {4, 3, 6, 3}) == ChordStatus::NoSolution);  // opposite sides differ
  CHECK(solve(tri, {3, 4, 5}) == ChordStatus::Solved);          // s = (1, 2, 3)
  CHECK(solve(tri, {2, 2, 6}) == ChordStatus::NoSolution);      // s_1 = -1
  CHECK(solve(tri, {2, 3, 4}) == ChordStatus::NoSolution);      // odd: s not integer
  CHECK(solve(tri, {2, 2, 2}) == ChordStatus::Solved);          // s = (1, 1, 1)
  CHECK(solve(pent, {2, 2, 2, 2, 2}) == ChordStatus::Solved);
  CHECK(solve(pent, {2, 2, 2, 2, 12}) == ChordStatus::NoSolution);
  // the wrong number of sides
  CHECK(solve(tri, {2, 2}) == ChordStatus::NoSolution);
  // the objective: among several solutions, the one nearest the targets
  const std::vector<std::vector<int>> w = {{1, 1}};
  const auto sol = quadflow::quantize_chords(w, {10}, {7., 3.});
  REQUIRE(sol.status == ChordStatus::Solved);
  CHECK(sol.s == std::vector<int>{7, 3});
}

TEST_CASE("quantize_chords: a spent time budget stops the search with the best so far",
          "[patterns]")
{
  // one side of 400 segments across 4 chords: 3 free chords, about 10^6 candidates once the
  // window around the targets is shrunk to max_candidates
  const std::vector<std::vector<int>> w = {{1, 1, 1, 1}};
  const std::vector<double> targets = {100., 100., 100., 100.};
  const auto full = quadflow::quantize_chords(w, {400}, targets);
  REQUIRE(full.status == quadflow::ChordStatus::Solved);
  CHECK_FALSE(full.out_of_time);
  quadflow::ChordOptions spent;
  spent.time_budget = 1e-12;
  const auto cut = quadflow::quantize_chords(w, {400}, targets, spent);
  CHECK(cut.out_of_time);
  // what it returns is a solution all the same, never better than the full search's
  REQUIRE(cut.status == quadflow::ChordStatus::Solved);
  CHECK(std::accumulate(cut.s.begin(), cut.s.end(), 0) == 400);
  CHECK(cut.score >= full.score);
}

TEST_CASE("match_pattern: a spent time budget still gives a first match", "[patterns]")
{
  const quadflow::PatternCatalogue catalogue = quadflow::builtin_patterns().catalogue;
  quadflow::ChordOptions spent;
  spent.time_budget = 1e-12;
  const quadflow::PatternMatch full = quadflow::match_pattern(catalogue, {10, 10, 10, 10}, 4);
  const quadflow::PatternMatch cut =
      quadflow::match_pattern(catalogue, {10, 10, 10, 10}, 4, spent);
  REQUIRE(full.pattern >= 0);
  CHECK(cut.pattern >= 0);
}

// the brute force below enumerates up to max(N)^chords candidates (pruned by the sides)
constexpr int kMostBruteForceChords = 8;

TEST_CASE("quantize_chords: exact optimum against brute force", "[patterns]")
{
  std::mt19937 rng(11);
  for(const Pattern &p : catalogue().patterns) {
    for(int trial = 0; trial < 20; trial++) {
      std::vector<int> s(p.chord_count);
      for(int &x : s) x = 1 + (int)(rng() % 5);
      const std::vector<int> N = sides_of(p, s);
      const std::vector<double> t = quadflow::chord_targets(p, N);
      const auto sol = quadflow::quantize_chords(p.w, N, t);
      REQUIRE(sol.status == quadflow::ChordStatus::Solved);
      INFO(p.name << " trial " << trial);
      if(p.chord_count > kMostBruteForceChords) {
        // hept7's 11 chords and oct8's 12 are past a brute force in seconds: the solution
        // solves the sides and scores no worse than the chords the sides were made from
        CHECK(sides_of(p, sol.s) == N);
        double drawn = 0.;
        for(int k = 0; k < p.chord_count; k++) {
          const double tk = std::max(t[k], 1.);
          drawn += (s[k] - tk) * (s[k] - tk) / tk;
        }
        CHECK(sol.score <= drawn + 1e-9);
        continue;
      }
      // brute force: every s_j from 1 up, pruned when a side's sum (the chords not yet
      // chosen at 1) exceeds N_i
      double best = 1e300;
      const int top = *std::max_element(N.begin(), N.end());
      std::vector<int> v(p.chord_count, 1);
      std::function<void(int)> assign = [&](int j) {
        for(int i = 0; i < p.side_count(); i++) {
          int sum = 0;
          for(int k = 0; k < p.chord_count; k++) sum += p.w[i][k] * (k < j ? v[k] : 1);
          if(sum > N[i]) return;
        }
        if(j == p.chord_count) {
          if(sides_of(p, v) != N) return;
          double e = 0.;
          for(int k = 0; k < p.chord_count; k++) {
            const double tk = std::max(t[k], 1.);
            e += (v[k] - tk) * (v[k] - tk) / tk;
          }
          best = std::min(best, e);
          return;
        }
        // a chord crossing no side is free: the quantizer takes round(t_j)
        const bool crosses = std::any_of(p.w.begin(), p.w.end(),
                                         [&](const std::vector<int> &r) { return r[j] > 0; });
        if(!crosses) {
          v[j] = std::max(1, (int)std::lround(t[j]));
          assign(j + 1);
          return;
        }
        for(v[j] = 1; v[j] <= top; v[j]++) assign(j + 1);
        v[j] = 1;
      };
      assign(0);
      CHECK(sol.score == Approx(best));
    }
  }
}

TEST_CASE("match_pattern: the fewest irregular vertices, over rotations", "[patterns]")
{
  auto name = [](const quadflow::PatternMatch &m) {
    return m.pattern < 0 ? std::string("none") : catalogue().patterns[m.pattern].name;
  };
  CHECK(name(quadflow::match_pattern(catalogue(), {5, 3, 5, 3}, 4)) == "quad4");
  // side 3 longer than side 1 by 4, sides 2 and 4 equal: the U transition, rotated
  const auto u = quadflow::match_pattern(catalogue(), {3, 4, 7, 4}, 4);
  CHECK(name(u) == "quad4-u");
  CHECK(u.rotation == 2);
  // two adjacent sides longer by the same count: a turning chord (quad4-t), or two
  // (quad4-l), both with two irregular vertices; by one, only quad4-t
  const auto l = name(quadflow::match_pattern(catalogue(), {4, 9, 9, 4}, 4));
  CHECK((l.rfind("quad4-t", 0) == 0 || l.rfind("quad4-l", 0) == 0));
  CHECK(name(quadflow::match_pattern(catalogue(), {11, 11, 10, 10}, 4)).rfind("quad4-t", 0) == 0);
  // differences 3 and 1: a turn and a U together
  CHECK(name(quadflow::match_pattern(catalogue(), {12, 11, 9, 10}, 4)).rfind("quad4-tu", 0) == 0);
  // a pentagon pent5 cannot take (s_4 would be 0), pent5-t can
  CHECK(name(quadflow::match_pattern(catalogue(), {5, 4, 3, 3, 5}, 5)).rfind("pent5-t", 0) == 0);
  CHECK(name(quadflow::match_pattern(catalogue(), {4, 5, 7}, 3)) == "tri3");
  CHECK(name(quadflow::match_pattern(catalogue(), {2, 2, 2, 2, 2}, 5)) == "pent5");
  CHECK(name(quadflow::match_pattern(catalogue(), {6, 8}, 2)) == "lens2");
  CHECK(name(quadflow::match_pattern(catalogue(), {40}, 1)) == "drop1");
  CHECK(name(quadflow::match_pattern(catalogue(), {40}, 0)) == "disk0");
  // no 6-corner pattern; and a triangle too thin for tri3
  CHECK(name(quadflow::match_pattern(catalogue(), {2, 2, 2, 2, 2, 2}, 6)) == "none");
  CHECK(name(quadflow::match_pattern(catalogue(), {2, 2, 8}, 3)) == "none");
  // the ring of disk0 follows the drawing: about a quarter of the radius in segments
  const auto d = quadflow::match_pattern(catalogue(), {80}, 0);
  const Pattern &disk = catalogue().patterns[d.pattern];
  CHECK(d.s[0] + d.s[1] == 40);
  CHECK(d.s[2] >= 3);
  CHECK(d.s[2] <= 12);
  CHECK(disk.w[0][2] == 0);
}

TEST_CASE("read_pattern: bad files name the file, the line and the fault", "[patterns]")
{
  const std::string dir = QUADFLOW_TEST_DATA "/patterns/";
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"clockwise.pat", "clockwise.pat:11: quad 0: not counter-clockwise"},
    {"wrong_w.pat", "wrong_w.pat:14: side 2: the layout's chords give w = 0 1"},
    {"hole.pat", "hole.pat:14: the quads have 8 boundary edges, the loop lists 4"},
    {"out_of_range.pat", "out_of_range.pat:11: quad 0: vertex 7 out of range 0..3"},
    {"truncated.pat", "truncated.pat:11: the file ends 1 lines too early"},
    {"flat_corner.pat", "flat_corner.pat:12: boundary vertex 3 is in 1 quads"},
    {"unknown_keyword.pat", "unknown_keyword.pat:2: unknown keyword 'pionts'"},
    {"same_place.pat", "same_place.pat:12: points 1 and 4 are at the same place"},
  };
  for(const auto &[file, message] : cases) {
    const quadflow::CatalogueReading c = quadflow::read_pattern_files({dir + file});
    INFO(file);
    REQUIRE(c.errors.size() == 1);
    CHECK_THAT(c.errors[0], Catch::Contains(message));
    CHECK(c.catalogue.patterns.empty());
  }
  const auto missing = quadflow::read_pattern_files({dir + "no_such_file.pat"});
  REQUIRE(missing.errors.size() == 1);
  CHECK_THAT(missing.errors[0], Catch::Contains("cannot be read"));
  // two files defining the same name
  const auto twice = quadflow::read_pattern_files({dir + "../../../patterns/quad4.pat",
                                                   dir + "../../../patterns/quad4.pat"});
  CHECK(twice.catalogue.patterns.size() == 1);
  REQUIRE(twice.errors.size() == 1);
  CHECK_THAT(twice.errors[0], Catch::Contains("a pattern named 'quad4' exists already"));
}

TEST_CASE("read_pattern: text errors", "[patterns]")
{
  CHECK_THAT(read_text("pattern a\npoints x\n").error, Catch::Contains("test.pat:2: 'points'"));
  CHECK_THAT(read_text("pattern a\npattern b\n").error, Catch::Contains("given twice"));
  CHECK_THAT(read_text("pattern a\n").error, Catch::Contains("'points' is missing"));
  CHECK_THAT(read_text("pattern a\npoints 1\n 0 zero\n").error,
             Catch::Contains("test.pat:3: not a number: zero"));
  CHECK_THAT(read_text("mirror maybe\n").error, Catch::Contains("yes or no"));
  // found by fuzz_pattern_reader: an id beyond int's range was converted (undefined)
  CHECK_THAT(read_text("pattern a\nquads 1\n 0 1 2 1e300\n").error,
             Catch::Contains("test.pat:3: vertex ids are integers"));
}

TEST_CASE("transfinite_interior: a grid from its four sides", "[patterns]")
{
  // a unit square with uniform sides: the interior of the regular grid, exactly
  const int N = 4, M = 3;
  std::vector<Eigen::Vector2d> bottom, top, left, right;
  for(int i = 0; i <= N; i++) {
    bottom.emplace_back(double(i) / N, 0.);
    top.emplace_back(double(i) / N, 1.);
  }
  for(int j = 0; j <= M; j++) {
    left.emplace_back(0., double(j) / M);
    right.emplace_back(1., double(j) / M);
  }
  auto x = quadflow::transfinite_interior(bottom, top, left, right);
  REQUIRE(x.size() == (N - 1) * (M - 1));
  for(int j = 1; j < M; j++)
    for(int i = 1; i < N; i++) {
      CHECK(x[(j - 1) * (N - 1) + i - 1].x() == Approx(double(i) / N));
      CHECK(x[(j - 1) * (N - 1) + i - 1].y() == Approx(double(j) / M));
    }
  // a periodic strip in a parametric plane (a cylinder): the right side is the left one
  // shifted by the period, the interior rows are straight
  for(auto &p : right) p.x() = 2 * M_PI;
  for(int i = 0; i <= N; i++) bottom[i].x() = top[i].x() = 2 * M_PI * i / N;
  x = quadflow::transfinite_interior(bottom, top, left, right);
  for(int j = 1; j < M; j++)
    for(int i = 1; i < N; i++) {
      CHECK(x[(j - 1) * (N - 1) + i - 1].x() == Approx(2 * M_PI * i / N));
      CHECK(x[(j - 1) * (N - 1) + i - 1].y() == Approx(double(j) / M));
    }
  CHECK_THROWS(quadflow::transfinite_interior(bottom, left, left, right));
}
