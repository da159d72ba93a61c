// Tests of include/quadflow/gf2_system.h
#include <catch2/catch.hpp>

#include <random>

#include "quadflow/gf2_system.h"

using quadflow::solve_gf2;

static std::vector<int> multiply(int C, const std::vector<std::vector<int>> &rows,
                                 const std::vector<uint8_t> &x) {
  std::vector<int> out;
  for (const auto &r : rows) {
    int s = 0;
    for (int c : r) s ^= x.at(c);
    (void)C;
    out.push_back(s);
  }
  return out;
}

// Seed, Section 2.2: the reduced row-echelon form of [A | b] for the four squares of Figure 1.
// It is row-equivalent to A, so it has the same solutions: the particular solution x(0) flips
// curves C1 and C4, and the first null-space vector v(1) is (1 0 1 0 1 0 0 0 0 0 0 0).
TEST_CASE("solve_gf2: the seed's four squares", "[gf2_system]") {
  const std::vector<std::vector<int>> rref = {
      {0, 4, 6, 7, 8, 9}, {1, 5, 8, 9, 10, 11}, {2, 4, 7, 9}, {3, 5, 9, 11}};
  const std::vector<int> b = {1, 0, 0, 1};
  const auto s = solve_gf2(12, rref, b);
  REQUIRE(s.consistent);
  CHECK(s.rank == 4);
  CHECK(s.particular == std::vector<uint8_t>{1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0});
  CHECK(s.free_columns == std::vector<int>{4, 5, 6, 7, 8, 9, 10, 11});
  REQUIRE(s.null_space.size() == 8);
  CHECK(s.null_space[0] == std::vector<uint8_t>{1, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0});
  // x2 = s2 + s5 + s6 + s7 + s8: v(6) (s6 = 1) has x1, x2, x3, x4 all set
  CHECK(s.null_space[5] == std::vector<uint8_t>{1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0});
  for (const auto &v : s.null_space) CHECK(multiply(12, rref, v) == std::vector<int>(4, 0));
}

TEST_CASE("solve_gf2: an inconsistent system names the rows that contradict", "[gf2_system]") {
  // x0 + x1 = 1, x1 + x2 = 0, x0 + x2 = 0: the three rows add up to 0 = 1; row 3 is unrelated
  const auto s = solve_gf2(4, {{0, 1}, {1, 2}, {0, 2}, {3}}, {1, 0, 0, 1});
  CHECK_FALSE(s.consistent);
  CHECK(s.inconsistent_rows == std::vector<int>{0, 1, 2});
}

TEST_CASE("solve_gf2: a column listed twice in a row cancels", "[gf2_system]") {
  const auto s = solve_gf2(2, {{0, 0, 1}}, {1});
  REQUIRE(s.consistent);
  CHECK(s.particular == std::vector<uint8_t>{0, 1});
  CHECK(s.free_columns == std::vector<int>{0});
}

TEST_CASE("solve_gf2: bad input throws", "[gf2_system]") {
  CHECK_THROWS_AS(solve_gf2(2, {{0, 2}}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(solve_gf2(2, {{0}}, {1, 0}), std::invalid_argument);
}

TEST_CASE("solve_gf2: random systems across word boundaries", "[gf2_system]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int C = 1 + int(rng() % 150), R = 1 + int(rng() % 80);
    std::vector<std::vector<int>> rows(R);
    for (auto &r : rows)
      for (int c = 0; c < C; ++c)
        if (rng() % 7 == 0) r.push_back(c);
    std::vector<uint8_t> x(C);
    for (auto &v : x) v = rng() & 1;
    const std::vector<int> b = multiply(C, rows, x);  // consistent by construction
    const auto s = solve_gf2(C, rows, b);
    REQUIRE(s.consistent);
    CHECK(multiply(C, rows, s.particular) == b);
    CHECK(int(s.null_space.size()) == C - s.rank);
    for (size_t k = 0; k < s.null_space.size(); ++k) {
      CHECK(multiply(C, rows, s.null_space[k]) == std::vector<int>(R, 0));
      CHECK(s.null_space[k][s.free_columns[k]] == 1);
    }
  }
}
