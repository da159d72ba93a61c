// src/core/gf2_system.cpp
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/gf2_system.h"

#include <stdexcept>
#include <string>

namespace quadflow {

namespace {

// One row of [A | b], bit-packed: bit c of word c / 64 is A(r, c); bit num_columns is b(r).
// Each row also remembers which original rows were added into it, to name the culprits of an
// inconsistency.
struct PackedRows {
  int columns = 0, words = 0;
  std::vector<uint64_t> bits;          // #R x words
  std::vector<std::vector<int>> origin;  // rows combined into each row

  uint64_t *row(int r) { return bits.data() + size_t(r) * words; }
  bool get(int r, int c) const { return (bits[size_t(r) * words + c / 64] >> (c % 64)) & 1u; }
  void flip(int r, int c) { bits[size_t(r) * words + c / 64] ^= uint64_t(1) << (c % 64); }
  void add_into(int target, int source) {
    uint64_t *t = row(target);
    const uint64_t *s = row(source);
    for (int w = 0; w < words; ++w) t[w] ^= s[w];
  }
  void swap_rows(int a, int b) {
    for (int w = 0; w < words; ++w) std::swap(row(a)[w], row(b)[w]);
    std::swap(origin[a], origin[b]);
  }
};

// Symmetric difference of two sorted lists of row ids.
std::vector<int> sym_diff(const std::vector<int> &a, const std::vector<int> &b) {
  std::vector<int> out;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i] < b[j])) out.push_back(a[i++]);
    else if (i == a.size() || b[j] < a[i]) out.push_back(b[j++]);
    else { ++i; ++j; }
  }
  return out;
}

}  // namespace

Gf2Solution solve_gf2(int num_columns, const std::vector<std::vector<int>> &rows,
                      const std::vector<int> &rhs, bool want_null_space) {
  if (num_columns < 0) throw std::invalid_argument("solve_gf2: negative number of columns");
  if (rhs.size() != rows.size())
    throw std::invalid_argument("solve_gf2: " + std::to_string(rows.size()) + " rows but " +
                                std::to_string(rhs.size()) + " right-hand sides");
  const int R = int(rows.size());
  PackedRows m;
  m.columns = num_columns;
  m.words = num_columns / 64 + 1;  // the extra bit holds b
  m.bits.assign(size_t(R) * m.words, 0);
  m.origin.resize(R);
  for (int r = 0; r < R; ++r) {
    for (int c : rows[r]) {
      if (c < 0 || c >= num_columns)
        throw std::invalid_argument("solve_gf2: row " + std::to_string(r) + " has column " +
                                    std::to_string(c) + " outside [0, " +
                                    std::to_string(num_columns) + ")");
      m.flip(r, c);
    }
    if (rhs[r] & 1) m.flip(r, num_columns);
    m.origin[r] = {r};
  }

  // Reduced row-echelon form, pivots taken column by column
  std::vector<int> pivot_row_of(num_columns, -1);
  std::vector<int> pivot_columns;
  int rank = 0;
  for (int c = 0; c < num_columns && rank < R; ++c) {
    int p = -1;
    for (int r = rank; r < R; ++r)
      if (m.get(r, c)) { p = r; break; }
    if (p < 0) continue;
    if (p != rank) m.swap_rows(p, rank);
    for (int r = 0; r < R; ++r)
      if (r != rank && m.get(r, c)) {
        m.add_into(r, rank);
        m.origin[r] = sym_diff(m.origin[r], m.origin[rank]);
      }
    pivot_row_of[c] = rank;
    pivot_columns.push_back(c);
    ++rank;
  }

  Gf2Solution s;
  s.rank = rank;
  s.consistent = true;
  for (int r = rank; r < R; ++r)
    if (m.get(r, num_columns)) {
      s.consistent = false;
      s.inconsistent_rows = m.origin[r];
      break;
    }

  for (int c = 0; c < num_columns; ++c)
    if (pivot_row_of[c] < 0) s.free_columns.push_back(c);

  s.particular.assign(num_columns, 0);
  if (s.consistent)
    for (int c : pivot_columns) s.particular[c] = m.get(pivot_row_of[c], num_columns);

  if (want_null_space) {
    s.null_space.reserve(s.free_columns.size());
    for (int f : s.free_columns) {
      std::vector<uint8_t> v(num_columns, 0);
      v[f] = 1;
      for (int c : pivot_columns)
        if (m.get(pivot_row_of[c], f)) v[c] = 1;
      s.null_space.push_back(std::move(v));
    }
  }
  return s;
}

}  // namespace quadflow
