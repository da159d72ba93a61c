// include/quadflow/time_budget.h: the seconds a stage may take, counted from when it starts.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <algorithm>
#include <chrono>

namespace quadflow {

/// A stage's time budget, counted from its construction. 0 seconds: no limit.
class TimeBudget {
 public:
  explicit TimeBudget(double seconds = 0.) : seconds_(seconds) {}

  /// Seconds since the construction.
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// True once a budget is given and more time than it has passed.
  bool spent() const { return seconds_ > 0. && elapsed() > seconds_; }
  /// What is left for a stage that follows: 0 when there is no limit, and a spent budget
  /// leaves a tiny one (kSpent), not none.
  double left() const { return seconds_ > 0. ? std::max(kSpent, seconds_ - elapsed()) : 0.; }

  static constexpr double kSpent = 1e-12;

 private:
  double seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// What a stage may take within two budgets' left(): the smaller, 0 only when neither has a
/// limit.
inline double within(double left_a, double left_b) {
  if (left_a <= 0.) return left_b;
  if (left_b <= 0.) return left_a;
  return std::min(left_a, left_b);
}

}  // namespace quadflow
