// include/quadflow/gf2_system.h: all solutions of A x = b over GF(2) (seed, Section 2.1).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <cstdint>
#include <vector>

namespace quadflow {

/// The solution set of A x = b over GF(2): x = particular + any sum of null_space vectors.
struct Gf2Solution {
  bool consistent = false;               ///< false: no x satisfies every row
  int rank = 0;                          ///< rank of A
  std::vector<uint8_t> particular;       ///< #C values in {0,1}: free variables set to 0
  std::vector<std::vector<uint8_t>> null_space;  ///< #C - rank vectors of #C values, one per
                                                 ///< free column (that column set to 1)
  std::vector<int> free_columns;         ///< #C - rank columns, ascending, matching null_space
  std::vector<int> inconsistent_rows;    ///< when !consistent: rows whose sum is 0 = 1
};

/// Gaussian elimination over GF(2) with bit-packed rows, to the reduced row-echelon form.
/// Dense in the columns: meant for the seed's baseline on small systems (memory #R x #C / 8
/// bytes), not for whole large models.
/// @param[in] num_columns  #C, the number of unknowns
/// @param[in] rows         #R rows, each a list of column ids in [0, #C); a column listed
///                         twice cancels (entries are counted mod 2)
/// @param[in] rhs          #R values; only their parity counts
/// @param[in] want_null_space  false: leave null_space empty (it is #C - rank dense vectors)
/// @return the solution set; throws std::invalid_argument on an id out of range
Gf2Solution solve_gf2(int num_columns, const std::vector<std::vector<int>> &rows,
                      const std::vector<int> &rhs, bool want_null_space = true);

}  // namespace quadflow
