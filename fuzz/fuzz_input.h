// fuzz/fuzz_input.h: reads small integers off a fuzzer's bytes (0 once they run out).
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <cstddef>
#include <cstdint>

namespace fuzz {

struct Input {
  const uint8_t *data;
  std::size_t size, at = 0;
  /// the next byte modulo n (n > 0)
  int next(int n) { return at < size ? data[at++] % n : 0; }
  bool done() const { return at >= size; }
};

/// Aborts with a message: a broken invariant is a crash the fuzzer keeps.
[[noreturn]] void fail(const char *what);

}  // namespace fuzz
